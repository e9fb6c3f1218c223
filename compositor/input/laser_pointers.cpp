#include "laser_pointers.hpp"

#include "compositor/input/seat.hpp"
#include "compositor/interact/interaction.hpp"
#include "compositor/output/output.hpp"
#include "compositor/render/overlay.hpp"
#include "compositor/server.hpp"
#include "compositor/util/event_time.hpp"
#include "compositor/util/timed_rows.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace bubbles {

namespace {

using steady = std::chrono::steady_clock;

constexpr int spot_size = 28; // output pixels
constexpr size_t kept_latencies = 1024;

// Each laser's colour, so that people tell their spots apart (RGB).
constexpr uint32_t spot_colours[] = {0xff3030, 0x30e040, 0x3080ff, 0xffd020, 0xe040e0, 0x20e0e0};

// A ring in the laser's colour with a dark rim, so that it shows on light and dark content.
wlr_texture* make_spot(wlr_renderer* renderer, uint32_t rgb) {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, spot_size, spot_size);
    cairo_t* cr = cairo_create(s);
    const double c = spot_size / 2.0;
    cairo_set_line_width(cr, 5);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
    cairo_arc(cr, c, c, c - 4, 0, 2 * M_PI);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 3);
    cairo_set_source_rgb(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0,
                         (rgb & 0xff) / 255.0);
    cairo_arc(cr, c, c, c - 4, 0, 2 * M_PI);
    cairo_stroke(cr);
    cairo_arc(cr, c, c, 2.5, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_destroy(cr);
    wlr_texture* t = render::texture_from_cairo(renderer, s);
    cairo_surface_destroy(s);
    return t;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(std::floor(p * double(v.size() - 1) + 0.5)))];
}

} // namespace

LaserPointers::LaserPointers(Server& server)
    : server_(server)
    , own_seats_(server.config.laser_own_seats)
    , script_(std::make_unique<ScriptPlayer<Row>>(
          server.loop, [this](std::span<const Row> rows) { play_frame(rows); },
          // Each laser keeps its last row until the script ends; then they go.
          [this] { apply(Source::script, {}); })) {}

LaserPointers::~LaserPointers() {
    script_.reset();
    for (const auto& l : lasers_)
        if (server_.interaction) server_.interaction->device_going(l->device->device());
    lasers_.clear();
    for (wlr_texture* t : spots_)
        if (t) wlr_texture_destroy(t);
}

void LaserPointers::configure() {
    if (server_.config.laser_own_seats == own_seats_) return;
    own_seats_ = server_.config.laser_own_seats;
    // Devices and seats anew: the next frame's tracks make them again in the new way.
    for (const auto& l : lasers_) {
        damage_spot(l->at);
        if (server_.interaction) server_.interaction->device_going(l->device->device());
    }
    lasers_.clear();
}

bool LaserPointers::owns(const wlr_input_device* device) const {
    for (const auto& l : lasers_)
        if (l->device->device() == device) return true;
    return false;
}

LaserPointers::Laser& LaserPointers::laser_for(Source source, int track) {
    for (auto& l : lasers_)
        if (l->source == source && l->track == track) return *l;
    // A laser whose track has gone takes the new one; else a new laser.
    for (auto& l : lasers_)
        if (!l->present && l->source == source) {
            l->track = track;
            return *l;
        }
    auto l = std::make_unique<Laser>();
    l->number = int(lasers_.size()) + 1;
    l->source = source;
    l->track = track;
    const std::string name = "laser-" + std::to_string(l->number);
    l->device = std::make_unique<LaserDevice>(name);
    if (own_seats_)
        l->seat = std::make_unique<LaserSeat>(server_, name, l->device->device());
    else
        server_.seat->add_input(l->device->device());
    lasers_.push_back(std::move(l));
    return *lasers_.back();
}

void LaserPointers::damage_spot(const warp::Vec2& at) {
    const double r = spot_size;
    server_.damage_table({at.x() - r, at.y() - r, at.x() + r, at.y() + r});
}

void LaserPointers::apply(Source source, const std::vector<LaserPoint>& points,
                          std::optional<steady::time_point> arrived) {
    const warp::Rect table = server_.table_box();
    const uint32_t time = event_time_msec();
    std::vector<Laser*> seen;
    for (const LaserPoint& p : points) {
        Laser& l = laser_for(source, p.track);
        seen.push_back(&l);
        // A laser that has not moved sends no motion: with lasers sharing the seat's cursor,
        // a resting one would pull it back from a moving one every frame.
        const bool moved = !l.present || (p.at - l.at).norm() > 1e-3;
        const bool pressed = p.button != l.button;
        if (!moved && !pressed) continue;
        damage_spot(l.at);
        l.present = true;
        l.at = p.at;
        damage_spot(l.at);
        if (moved)
            l.device->move_to((p.at.x() - table.x0) / table.width(),
                              (p.at.y() - table.y0) / table.height(), time);
        if (pressed) {
            l.button = p.button;
            l.device->button(p.button, time);
            if (p.button) ++clicks_;
        }
        l.device->frame();
        ++events_;
    }
    // Lasers of this source that are not in the frame are gone: their button is let go.
    for (auto& l : lasers_) {
        if (l->source != source || !l->present ||
            std::find(seen.begin(), seen.end(), l.get()) != seen.end())
            continue;
        l->present = false;
        damage_spot(l->at);
        if (l->button) {
            l->button = false;
            l->device->button(false, time);
            l->device->frame();
        }
    }
    if (arrived && !points.empty()) {
        latencies_ms_.push_back(
            std::chrono::duration<double, std::milli>(steady::now() - *arrived).count());
        if (latencies_ms_.size() > kept_latencies) latencies_ms_.pop_front();
    }
}

std::string LaserPointers::play(const std::string& path) {
    std::vector<TimedRow> read;
    if (std::string error = read_timed_rows(path, "t_ms,laser,x,y,button", read); !error.empty())
        return error;
    std::vector<Row> rows;
    for (const TimedRow& r : read) {
        const auto& v = r.value;
        const auto where = path + ":" + std::to_string(r.line) + ": ";
        if (v[1] < 1 || v[1] > 64 || v[1] != std::floor(v[1]))
            return where + "laser must be a whole number from 1 to 64";
        if (v[4] != 0 && v[4] != 1) return where + "button must be 0 or 1";
        rows.push_back({v[0], int(v[1]), {v[2], v[3]}, v[4] == 1});
    }
    // A script that is playing stops; its lasers go.
    apply(Source::script, {});
    script_path_ = path;
    script_->play(std::move(rows));
    return "";
}

void LaserPointers::play_frame(std::span<const Row> rows) {
    std::vector<LaserPoint> frame;
    for (const auto& l : lasers_)
        if (l->source == Source::script && l->present)
            frame.push_back({l->track, l->at, l->button});
    for (const Row& r : rows) {
        const auto it = std::find_if(frame.begin(), frame.end(),
                                     [&](const LaserPoint& p) { return p.track == r.laser; });
        if (it != frame.end())
            *it = {r.laser, r.at, r.button};
        else
            frame.push_back({r.laser, r.at, r.button});
    }
    apply(Source::script, frame);
}

nlohmann::json LaserPointers::status() const {
    nlohmann::json lasers = nlohmann::json::array();
    for (const auto& l : lasers_)
        lasers.push_back({{"laser", l->number},
                          {"source", l->source == Source::camera ? "camera" : "script"},
                          {"track", l->track},
                          {"present", l->present},
                          {"x", l->at.x()},
                          {"y", l->at.y()},
                          {"button", l->button}});
    const std::vector<double> lat(latencies_ms_.begin(), latencies_ms_.end());
    return {{"seats", own_seats_ ? "own" : "shared"},
            {"lasers", lasers},
            {"events", events_},
            {"presses", clicks_},
            {"playing", script_->playing()},
            {"script", script_path_},
            {"script_rows", script_->rows().size()},
            {"script_ms", script_->duration_ms()},
            {"latency_ms",
             {{"samples", lat.size()},
              {"median", percentile(lat, 0.5)},
              {"p95", percentile(lat, 0.95)},
              {"max", lat.empty() ? 0 : *std::max_element(lat.begin(), lat.end())}}}};
}

void LaserPointers::prepare() {
    // Textures are made outside a frame's rendering: wlroots does not allow it inside.
    if (!spots_.empty() || lasers_.empty()) return;
    for (uint32_t rgb : spot_colours) spots_.push_back(make_spot(server_.renderer, rgb));
}

void LaserPointers::render(Output& output, const pixman_region32_t& damage) {
    const warp::Similarity to_output = output.table_to_output();
    const warp::Vec2 half(spot_size / 2.0, spot_size / 2.0);
    for (const auto& l : lasers_) {
        if (!l->present) continue;
        const size_t colour = size_t(l->number - 1) % std::size(spot_colours);
        if (colour >= spots_.size() || !spots_[colour]) continue;
        render::draw_overlay(server_.renderer, output.wlr, to_output, spots_[colour],
                             l->at - half / to_output.scale, damage);
    }
}

} // namespace bubbles
