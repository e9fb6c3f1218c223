#include "tabletop_sim.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>
#include <sstream>

namespace bubbles::sensing {

namespace {

using nlohmann::json;

// Reading a scene: every value checked, the error naming where it is.
class SceneReader {
public:
    std::string error;

    double number(const json& j, const char* key, double fallback, const std::string& where,
                  double lo = -1e9, double hi = 1e9) {
        if (!j.contains(key)) return fallback;
        const json& v = j[key];
        if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
            v.get<double>() > hi) {
            fail(where + "." + key + " must be a number from " + text(lo) + " to " + text(hi));
            return fallback;
        }
        return v.get<double>();
    }
    warp::Vec2 pair(const json& j, const char* key, warp::Vec2 fallback, const std::string& where) {
        if (!j.contains(key)) return fallback;
        const json& v = j[key];
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
            fail(where + "." + key + " must be [x, y]");
            return fallback;
        }
        return {v[0].get<double>(), v[1].get<double>()};
    }
    // [x, y, width, height] with a positive size: the corner and the size.
    std::optional<std::pair<warp::Vec2, warp::Vec2>> box(const json& b, const std::string& where) {
        if (!b.is_array() || b.size() != 4 || !b[0].is_number() || !b[1].is_number() ||
            !b[2].is_number() || !b[3].is_number() || b[2].get<double>() <= 0 ||
            b[3].get<double>() <= 0) {
            fail(where + " must be [x, y, width, height] with a positive size");
            return std::nullopt;
        }
        return std::pair{warp::Vec2(b[0].get<double>(), b[1].get<double>()),
                         warp::Vec2(b[2].get<double>(), b[3].get<double>())};
    }
    // [[t, x, y], ...] with t rising; empty on any fault.
    std::vector<std::pair<double, warp::Vec2>> timed_points(const json& v,
                                                            const std::string& where) {
        std::vector<std::pair<double, warp::Vec2>> out;
        if (!v.is_array()) return out;
        for (const json& p : v) {
            if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
                !p[2].is_number() || (!out.empty() && p[0].get<double>() <= out.back().first)) {
                fail(where + " must be [[t, x, y], ...] in time order");
                return {};
            }
            out.push_back({p[0].get<double>(), {p[1].get<double>(), p[2].get<double>()}});
        }
        return out;
    }
    // [[from, to], ...] seconds, each from < to.
    std::vector<std::pair<double, double>> spans(const json& v, const std::string& where) {
        std::vector<std::pair<double, double>> out;
        for (const json& p : v.is_array() ? v : json::array()) {
            if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
                p[0].get<double>() >= p[1].get<double>()) {
                fail(where + " must be [[from, to], ...] seconds with from < to");
                return {};
            }
            out.push_back({p[0].get<double>(), p[1].get<double>()});
        }
        if (!v.is_array()) fail(where + " must be [[from, to], ...] seconds with from < to");
        return out;
    }
    // [r, g, b], each from 0 to 1.
    cv::Vec3f colour(const json& j, const char* key, cv::Vec3f fallback, const std::string& where) {
        if (!j.contains(key)) return fallback;
        const json& k = j[key];
        bool ok = k.is_array() && k.size() == 3;
        cv::Vec3f out;
        for (size_t ch = 0; ok && ch < 3; ++ch) {
            ok = k[ch].is_number() && k[ch].get<double>() >= 0 && k[ch].get<double>() <= 1;
            if (ok) out[int(ch)] = k[ch].get<float>();
        }
        if (!ok) fail(where + "." + key + " must be [r, g, b], each from 0 to 1");
        return ok ? out : fallback;
    }
    void fail(std::string message) {
        if (error.empty()) error = std::move(message);
    }

private:
    static std::string text(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }
};

// The object's footprint at time t, drawn into a mask of the table's size. OpenCV's
// rasteriser with sub-pixel vertices (4 fractional bits): a pixel is in when its centre is,
// to within a sixteenth of a pixel.
cv::Mat1b footprint(const SimObject& o, const warp::Vec2& offset, cv::Size size) {
    cv::Mat1b m(size, uchar(0));
    constexpr int shift = 4;
    constexpr double one = 1 << shift;
    const auto fixed = [&](double x, double y) {
        return cv::Point(int(std::lround((x + offset.x()) * one)),
                         int(std::lround((y + offset.y()) * one)));
    };
    switch (o.shape) {
    case SimObject::Shape::box: {
        // Pixel centres from x0 to x1 - 1 inclusive: the box's half-open extent.
        const double x0 = o.points[0].x(), y0 = o.points[0].y();
        const double x1 = x0 + o.points[1].x() - 1, y1 = y0 + o.points[1].y() - 1;
        const std::vector<cv::Point> corners = {fixed(x0, y0), fixed(x1, y0), fixed(x1, y1),
                                                fixed(x0, y1)};
        cv::fillConvexPoly(m, corners, 255, cv::LINE_8, shift);
        break;
    }
    case SimObject::Shape::disc:
        cv::circle(m, fixed(o.points[0].x(), o.points[0].y()),
                   int(std::lround(o.points[1].x() * one)), 255, cv::FILLED, cv::LINE_8, shift);
        break;
    case SimObject::Shape::polygon: {
        std::vector<cv::Point> corners;
        for (const auto& p : o.points) corners.push_back(fixed(p.x(), p.y()));
        cv::fillPoly(m, std::vector<std::vector<cv::Point>>{corners}, 255, cv::LINE_8, shift);
        break;
    }
    }
    return m;
}

bool present(double appears, double vanishes, double t) {
    return t >= appears && t < vanishes;
}

const std::pair<double, double>* span_at(const std::vector<std::pair<double, double>>& spans,
                                         double t) {
    for (const auto& s : spans)
        if (t >= s.first && t < s.second) return &s;
    return nullptr;
}

// The velocity a smooth path has at its way point i: the slope between its neighbours.
warp::Vec2 path_tangent(const std::vector<std::pair<double, warp::Vec2>>& path, size_t i) {
    const size_t a = i ? i - 1 : 0, b = std::min(i + 1, path.size() - 1);
    return (path[b].second - path[a].second) / (path[b].first - path[a].first);
}

warp::Vec2 laser_position(const SimLaser& l, double t) {
    if (l.lissajous) {
        const SimLaser::Lissajous& c = *l.lissajous;
        return {
            c.centre.x() + c.radius.x() * std::sin(2 * CV_PI * c.frequency.x() * t + c.phase.x()),
            c.centre.y() + c.radius.y() * std::sin(2 * CV_PI * c.frequency.y() * t + c.phase.y())};
    }
    if (l.path.empty()) return l.at + l.velocity * (t - l.appears);
    if (t <= l.path.front().first) return l.path.front().second;
    for (size_t i = 1; i < l.path.size(); ++i)
        if (t < l.path[i].first) {
            const auto& [t0, p0] = l.path[i - 1];
            const auto& [t1, p1] = l.path[i];
            const double u = (t - t0) / (t1 - t0);
            if (!l.smooth) return p0 + (p1 - p0) * u;
            // Cubic Hermite through the way points (Catmull-Rom tangents): the velocity runs
            // on without a jump from one stretch to the next, as a hand's does.
            const double h = t1 - t0, u2 = u * u, u3 = u2 * u;
            return p0 * (2 * u3 - 3 * u2 + 1) +
                   path_tangent(l.path, i - 1) * (h * (u3 - 2 * u2 + u)) + p1 * (3 * u2 - 2 * u3) +
                   path_tangent(l.path, i) * (h * (u3 - u2));
        }
    return l.path.back().second;
}

} // namespace

std::optional<SimScene> parse_scene(const std::string& text, std::string& error) {
    const json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
        error = "a scene is a JSON object";
        return std::nullopt;
    }
    SceneReader r;
    SimScene s;
    // Sizes are checked before they become ints: a double past int's range has no int.
    const auto picture_size = [&](const warp::Vec2& size, const char* what, int& w, int& h) {
        if (!r.error.empty()) return;
        if (!(size.x() >= 16 && size.y() >= 16 && size.x() <= 8192 && size.y() <= 8192)) {
            r.fail(std::string(what) + " must be 16 to 8192 pixels a side");
            return;
        }
        w = int(size.x());
        h = int(size.y());
    };
    picture_size(r.pair(doc, "table", {640, 480}, "scene"), "scene.table", s.table_width,
                 s.table_height);
    s.table_albedo = r.number(doc, "table_albedo", s.table_albedo, "scene", 0, 1);
    s.ambient = r.number(doc, "ambient", s.ambient, "scene", 0, 1);
    s.parallax = r.pair(doc, "parallax", s.parallax, "scene");
    s.shadow = r.pair(doc, "shadow", s.shadow, "scene");
    s.fps = r.number(doc, "fps", s.fps, "scene", 0.1, 1000);
    s.seed = unsigned(r.number(doc, "seed", 1, "scene", 0, 1e9));
    if (doc.contains("projector")) {
        const json& pr = doc["projector"];
        if (pr != "own" && pr != "compositor")
            r.fail("scene.projector must be \"own\" (its stripes) or \"compositor\"");
        s.projected_only = pr == "compositor";
    }
    if (doc.contains("stripes")) {
        const json& st = doc["stripes"];
        s.stripe_period = r.number(st, "period", s.stripe_period, "scene.stripes", 2, 1000);
        s.stripe_orientation = r.number(st, "orientation", 0, "scene.stripes", -360, 360);
        s.stripe_contrast = r.number(st, "contrast", s.stripe_contrast, "scene.stripes", 0, 1);
    }
    s.camera_width = s.table_width;
    s.camera_height = s.table_height;
    if (doc.contains("camera")) {
        const json& c = doc["camera"];
        picture_size(
            r.pair(c, "size", {double(s.camera_width), double(s.camera_height)}, "scene.camera"),
            "scene.camera.size", s.camera_width, s.camera_height);
        s.blur = r.number(c, "blur", s.blur, "scene.camera", 0, 20);
        s.noise = r.number(c, "noise", s.noise, "scene.camera", 0, 100);
        s.gain = r.number(c, "gain", s.gain, "scene.camera", 0, 10);
        if (c.contains("homography")) {
            const json& h = c["homography"];
            bool ok = h.is_array() && h.size() == 3;
            for (size_t i = 0; ok && i < 3; ++i) {
                ok = h[i].is_array() && h[i].size() == 3;
                for (size_t k = 0; ok && k < 3; ++k) {
                    ok = h[i][k].is_number();
                    if (ok) s.table_to_camera(int(i), int(k)) = h[i][k].get<double>();
                }
            }
            if (!ok) r.fail("scene.camera.homography must be 3 rows of 3 numbers");
        }
    }
    if (doc.contains("objects")) {
        if (!doc["objects"].is_array()) r.fail("scene.objects must be an array");
        int i = 0;
        for (const json& o : doc["objects"].is_array() ? doc["objects"] : json::array()) {
            const std::string where = "scene.objects[" + std::to_string(i++) + "]";
            if (!o.is_object()) {
                r.fail(where + " must be an object");
                continue;
            }
            SimObject obj;
            obj.name = where;
            if (o.contains("name")) {
                if (o["name"].is_string())
                    obj.name = o["name"].get<std::string>();
                else
                    r.fail(where + ".name must be a string");
            }
            if (o.contains("box")) {
                const auto box = r.box(o["box"], where + ".box");
                if (!box) continue;
                obj.shape = SimObject::Shape::box;
                obj.points = {box->first, box->second};
            } else if (o.contains("disc")) {
                const json& d = o["disc"];
                if (!d.is_array() || d.size() != 3 || !d[0].is_number() || !d[1].is_number() ||
                    !d[2].is_number() || d[2].get<double>() <= 0) {
                    r.fail(where + ".disc must be [x, y, radius] with a positive radius");
                    continue;
                }
                obj.shape = SimObject::Shape::disc;
                obj.points = {{d[0].get<double>(), d[1].get<double>()}, {d[2].get<double>(), 0}};
            } else if (o.contains("polygon")) {
                const json& p = o["polygon"];
                obj.shape = SimObject::Shape::polygon;
                for (const json& q : p.is_array() ? p : json::array())
                    if (q.is_array() && q.size() == 2 && q[0].is_number() && q[1].is_number())
                        obj.points.push_back({q[0].get<double>(), q[1].get<double>()});
                if (!p.is_array() || obj.points.size() < 3 || obj.points.size() != p.size()) {
                    r.fail(where + ".polygon must be at least 3 points [x, y]");
                    continue;
                }
            } else {
                r.fail(where + " needs a box, a disc or a polygon");
                continue;
            }
            obj.albedo = r.number(o, "albedo", obj.albedo, where, 0, 1);
            obj.height = r.number(o, "height", 0, where, 0, 1000);
            obj.unevenness = r.number(o, "unevenness", 0, where, 0, 1000);
            obj.appears = r.number(o, "appears", 0, where, 0, 1e9);
            obj.vanishes = r.number(o, "vanishes", 1e300, where, 0, 1e300);
            obj.velocity = r.pair(o, "velocity", {0, 0}, where);
            if (o.contains("obstacle")) {
                if (o["obstacle"].is_boolean())
                    obj.obstacle = o["obstacle"].get<bool>();
                else
                    r.fail(where + ".obstacle must be true or false");
            }
            s.objects.push_back(std::move(obj));
        }
    }
    if (doc.contains("lasers")) {
        if (!doc["lasers"].is_array()) r.fail("scene.lasers must be an array");
        int i = 0;
        for (const json& l : doc["lasers"].is_array() ? doc["lasers"] : json::array()) {
            const std::string where = "scene.lasers[" + std::to_string(i++) + "]";
            if (!l.is_object()) {
                r.fail(where + " must be an object");
                continue;
            }
            SimLaser laser;
            laser.at = r.pair(l, "at", {0, 0}, where);
            laser.velocity = r.pair(l, "velocity", {0, 0}, where);
            laser.appears = r.number(l, "appears", 0, where, 0, 1e9);
            laser.vanishes = r.number(l, "vanishes", 1e300, where, 0, 1e300);
            if (l.contains("path")) {
                laser.path = r.timed_points(l["path"], where + ".path");
                if (laser.path.empty())
                    r.fail(where + ".path must be [[t, x, y], ...] in time order");
            }
            if (l.contains("smooth")) {
                if (l["smooth"].is_boolean())
                    laser.smooth = l["smooth"].get<bool>();
                else
                    r.fail(where + ".smooth must be true or false");
            }
            if (l.contains("lissajous")) {
                const json& c = l["lissajous"];
                const std::string at = where + ".lissajous";
                if (!c.is_object()) r.fail(at + " must be an object");
                SimLaser::Lissajous figure;
                figure.centre = r.pair(c, "centre", {0, 0}, at);
                figure.radius = r.pair(c, "radius", {0, 0}, at);
                figure.frequency = r.pair(c, "frequency", {0, 0}, at);
                figure.phase = r.pair(c, "phase", {0, 0}, at);
                laser.lissajous = figure;
            }
            if (l.contains("tremor")) {
                const json& k = l["tremor"];
                const bool ok = k.is_array() && k.size() == 3 && k[0].is_number() &&
                                k[1].is_number() && k[2].is_number() && k[0].get<double>() >= 0 &&
                                k[0].get<double>() <= 50 && k[1].get<double>() > 0 &&
                                k[2].get<double>() >= k[1].get<double>() &&
                                k[2].get<double>() <= 100;
                if (ok) {
                    laser.tremor = k[0].get<double>();
                    laser.tremor_low = k[1].get<double>();
                    laser.tremor_high = k[2].get<double>();
                } else {
                    r.fail(where + ".tremor must be [amplitude 0 to 50 px, low, high Hz] with "
                                   "0 < low <= high <= 100");
                }
            }
            laser.colour = r.colour(l, "colour", laser.colour, where);
            laser.held_colour = r.colour(l, "held_colour", laser.held_colour, where);
            laser.level = r.number(l, "level", laser.level, where, 1, 1e6);
            laser.spot = r.number(l, "spot", laser.spot, where, 0.3, 20);
            if (l.contains("bloom")) {
                const json& b = l["bloom"];
                if (b.is_array() && b.size() == 2 && b[0].is_number() && b[1].is_number() &&
                    b[0].get<double>() >= 0.3 && b[0].get<double>() <= 50 &&
                    b[1].get<double>() >= 0 && b[1].get<double>() <= 1) {
                    laser.bloom = b[0].get<double>();
                    laser.bloom_share = b[1].get<double>();
                } else {
                    r.fail(where +
                           ".bloom must be [sigma 0.3 to 50 px, share of the level 0 to 1]");
                }
            }
            if (l.contains("trigger")) {
                if (l["trigger"] == "blink")
                    laser.trigger = SimLaser::Trigger::blink;
                else if (l["trigger"] == "colour")
                    laser.trigger = SimLaser::Trigger::colour;
                else
                    r.fail(where + ".trigger must be \"blink\" or \"colour\"");
            }
            laser.blink_off = int(r.number(l, "blink_off", 3, where, 1, 100));
            laser.blink_on = int(r.number(l, "blink_on", 3, where, 1, 100));
            if (l.contains("presses")) laser.presses = r.spans(l["presses"], where + ".presses");
            if (l.contains("dropouts"))
                laser.dropouts = r.spans(l["dropouts"], where + ".dropouts");
            s.lasers.push_back(std::move(laser));
        }
    }
    if (doc.contains("content")) {
        if (!doc["content"].is_array()) r.fail("scene.content must be an array");
        int i = 0;
        for (const json& c : doc["content"].is_array() ? doc["content"] : json::array()) {
            const std::string where = "scene.content[" + std::to_string(i++) + "]";
            if (!c.is_object()) {
                r.fail(where + " must be an object");
                continue;
            }
            const auto box = r.box(c.contains("box") ? c["box"] : json(), where + ".box");
            if (!box) continue;
            SimContent content;
            content.corner = box->first;
            content.size = box->second;
            content.colour = r.colour(c, "colour", content.colour, where);
            s.content.push_back(content);
        }
    }
    if (!r.error.empty()) {
        error = r.error;
        return std::nullopt;
    }
    return s;
}

std::optional<SimScene> load_scene(const std::string& path, std::string& error) {
    std::ifstream in(path);
    if (!in) {
        error = path + ": cannot read the scene";
        return std::nullopt;
    }
    std::stringstream text;
    text << in.rdbuf();
    auto scene = parse_scene(text.str(), error);
    if (!scene) error = path + ": " + error;
    return scene;
}

TabletopSimulator::TabletopSimulator(SimScene scene)
    : scene_(std::move(scene)) {
    // Each object's unevenness: smooth noise (a coarse random grid, interpolated), fixed by
    // the scene's seed so that a scene always looks the same.
    std::mt19937 random(scene_.seed);
    std::normal_distribution<float> normal(0, 1);
    const cv::Size table(scene_.table_width, scene_.table_height);
    for (const SimObject& o : scene_.objects) {
        cv::Mat1f coarse(std::max(2, table.height / 6), std::max(2, table.width / 6));
        for (auto& v : coarse) v = normal(random);
        cv::Mat1f fine;
        cv::resize(coarse, fine, table, 0, 0, cv::INTER_CUBIC);
        roughness_.push_back(fine * float(o.unevenness));
    }
    // The hands' tremor, drawn apart from the unevenness so that adding a laser changes no
    // object.
    std::mt19937 tremble(scene_.seed * 7u + 3u);
    std::uniform_real_distribution<double> unit(0, 1);
    for (const SimLaser& l : scene_.lasers) {
        Tremor t;
        for (int i = 0; i < 4; ++i) {
            t.frequency[i] = l.tremor_low + (l.tremor_high - l.tremor_low) * unit(tremble);
            t.phase[i] = 2 * CV_PI * unit(tremble);
        }
        tremors_.push_back(t);
    }
    // The stripes do not change: made once, not every frame.
    stripes().convertTo(stripe_light_, CV_32F, 1.0 / 255);
}

cv::Mat1b TabletopSimulator::stripes() const {
    cv::Mat1b out(scene_.table_height, scene_.table_width);
    const double theta = scene_.stripe_orientation * CV_PI / 180;
    const double k = 2 * CV_PI / scene_.stripe_period;
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x)
            out(y, x) = cv::saturate_cast<uchar>(
                255 * (0.5 + 0.5 * scene_.stripe_contrast *
                                 std::cos(k * (x * std::cos(theta) + y * std::sin(theta)))));
    return out;
}

std::vector<SimPointer> TabletopSimulator::pointers_at(double t) const {
    std::vector<SimPointer> out;
    for (size_t i = 0; i < scene_.lasers.size(); ++i) {
        const SimLaser& l = scene_.lasers[i];
        if (!present(l.appears, l.vanishes, t)) continue;
        SimPointer p;
        p.laser = int(i);
        p.at = laser_position(l, t);
        if (l.tremor > 0) {
            const Tremor& k = tremors_[i];
            double d[4];
            for (int n = 0; n < 4; ++n)
                d[n] = l.tremor / 2 * std::sin(2 * CV_PI * k.frequency[n] * t + k.phase[n]);
            p.at += warp::Vec2(d[0] + d[1], d[2] + d[3]);
        }
        const auto* press = span_at(l.presses, t);
        p.button = press != nullptr;
        p.visible = span_at(l.dropouts, t) == nullptr;
        if (press && l.trigger == SimLaser::Trigger::blink) {
            // The pointer's own rhythm, in frames from the press: off first, then on.
            const long n = std::lround((t - press->first) * scene_.fps);
            if (n % (l.blink_off + l.blink_on) < l.blink_off) p.visible = false;
        }
        out.push_back(p);
    }
    return out;
}

SimFrame TabletopSimulator::render(double t, const cv::Mat& projected) const {
    const cv::Size table(scene_.table_width, scene_.table_height);
    cv::Mat1f light_source;
    if (projected.empty() && scene_.projected_only) {
        light_source = cv::Mat1f(table, 0.f);
    } else if (projected.empty()) {
        light_source = stripe_light_;
    } else {
        cv::Mat grey = projected;
        if (projected.channels() == 3) cv::cvtColor(projected, grey, cv::COLOR_BGR2GRAY);
        if (projected.channels() == 4) cv::cvtColor(projected, grey, cv::COLOR_BGRA2GRAY);
        cv::Mat resized;
        cv::resize(grey, resized, table, 0, 0, cv::INTER_AREA);
        resized.convertTo(light_source, CV_32F, 1.0 / 255);
    }
    // The surface: height and albedo of the topmost object at each table pixel. The frame's
    // big images live in scratch_ from one frame to the next: fresh ones every frame cost
    // more in page faults than the rendering itself.
    Scratch& k = scratch_;
    k.height.create(table);
    k.height.setTo(0.f);
    k.albedo.create(table);
    k.albedo.setTo(float(scene_.table_albedo));
    cv::Mat1f &height = k.height, &albedo = k.albedo;
    bool raised_any = false;
    cv::Mat1b truth(table, uchar(0)), shadow(table, uchar(0));
    std::vector<size_t> order;
    for (size_t i = 0; i < scene_.objects.size(); ++i)
        if (present(scene_.objects[i].appears, scene_.objects[i].vanishes, t)) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return scene_.objects[a].height < scene_.objects[b].height;
    });
    for (size_t i : order) {
        const SimObject& o = scene_.objects[i];
        const warp::Vec2 offset = o.velocity * (t - o.appears);
        const cv::Mat1b mask = footprint(o, offset, table);
        cv::add(roughness_[i], cv::Scalar(o.height), k.raised);
        k.raised.copyTo(height, mask);
        raised_any = raised_any || o.height > 0 || o.unevenness > 0;
        albedo.setTo(float(o.albedo), mask);
        if (o.obstacle) truth |= mask;
        if (o.height > 0) {
            // Its shadow: the footprint displaced along the projector's direction.
            const warp::Vec2 cast = offset + scene_.shadow * o.height;
            cv::Mat1b s = footprint(o, cast, table);
            s.setTo(0, mask);
            shadow |= s;
        }
    }
    // Shadows fall where the surface is lower than what throws them: on the table and on
    // lower objects alike, approximated by the footprint test above.
    truth |= shadow;
    // The light each surface point takes: what the projector meant for a point displaced by
    // the height along the parallax direction.
    cv::Mat1f light;
    if (raised_any) {
        k.map_x.create(table);
        k.map_y.create(table);
        for (int y = 0; y < table.height; ++y)
            for (int x = 0; x < table.width; ++x) {
                k.map_x(y, x) = float(x - scene_.parallax.x() * double(height(y, x)));
                k.map_y(y, x) = float(y - scene_.parallax.y() * double(height(y, x)));
            }
        cv::remap(light_source, k.light, k.map_x, k.map_y, cv::INTER_LINEAR, cv::BORDER_REFLECT);
        light = k.light;
    } else if (!scene_.content.empty() && !scene_.projected_only) {
        light_source.copyTo(k.light); // the content is drawn into it
        light = k.light;
    } else {
        light = light_source; // a flat table takes the light as it is meant
    }
    // Projected content tints the light it falls in (in table coordinates, like the light).
    const bool tinted = !scene_.content.empty();
    if (tinted) {
        k.tint.create(table);
        k.tint.setTo(cv::Vec3f(1, 1, 1));
    }
    cv::Mat3f& tint = k.tint;
    for (const SimContent& c : scene_.content) {
        const cv::Rect box =
            cv::Rect(int(std::lround(c.corner.x())), int(std::lround(c.corner.y())),
                     int(std::lround(c.size.x())), int(std::lround(c.size.y()))) &
            cv::Rect(0, 0, table.width, table.height);
        // BGR, as the camera's picture.
        tint(box).setTo(cv::Vec3f(c.colour[2], c.colour[1], c.colour[0]));
        if (!scene_.projected_only) light(box).setTo(1.f);
    }
    k.seen.create(table);
    const float amb = float(scene_.ambient);
    for (int y = 0; y < table.height; ++y) {
        cv::Vec3f* row = k.seen.ptr<cv::Vec3f>(y);
        const cv::Vec3f* tint_row = tinted ? tint.ptr<cv::Vec3f>(y) : nullptr;
        for (int x = 0; x < table.width; ++x) {
            const float direct = shadow(y, x) ? 0.f : light(y, x);
            const float a = albedo(y, x);
            if (tint_row) {
                const cv::Vec3f& c = tint_row[x];
                row[x] = cv::Vec3f(a * (amb + (1 - amb) * direct * c[0]),
                                   a * (amb + (1 - amb) * direct * c[1]),
                                   a * (amb + (1 - amb) * direct * c[2]));
            } else {
                const float v = a * (amb + (1 - amb) * direct);
                row[x] = cv::Vec3f(v, v, v);
            }
        }
    }
    // The camera: its homography, its lens, its sensor.
    const cv::Size camera(scene_.camera_width, scene_.camera_height);
    const bool straight = scene_.table_to_camera == cv::Matx33d::eye() && camera == table;
    if (!straight)
        cv::warpPerspective(k.seen, k.through, cv::Mat(scene_.table_to_camera), camera,
                            cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    cv::Mat3f& through = straight ? k.seen : k.through;
    if (scene_.blur > 0) cv::GaussianBlur(through, k.blurred, cv::Size(), scene_.blur);
    (scene_.blur > 0 ? k.blurred : through).convertTo(k.colour, CV_32FC3, 255 * scene_.gain);
    cv::Mat3f& colour = k.colour;
    SimFrame frame;
    frame.time = t;
    frame.pointers = pointers_at(t);
    for (const SimPointer& p : frame.pointers) {
        if (!p.visible) continue;
        const SimLaser& l = scene_.lasers[size_t(p.laser)];
        const bool green = p.button && l.trigger == SimLaser::Trigger::colour;
        const warp::Vec2 at = p.at;
        frame.lasers.push_back(at);
        const cv::Vec3d h = scene_.table_to_camera * cv::Vec3d(at.x(), at.y(), 1);
        const cv::Point2d c(h[0] / h[2], h[1] / h[2]);
        // A laser dot: a bright spot, its core saturating the sensor, and its bloom, both in
        // the laser's colour (BGR, as the picture).
        const cv::Vec3f& rgb = green ? l.held_colour : l.colour;
        const cv::Vec3f glow = cv::Vec3f(rgb[2], rgb[1], rgb[0]) * float(l.level);
        const int reach = int(std::ceil(3 * std::max(l.spot, l.bloom)));
        for (int y = int(c.y) - reach; y <= int(c.y) + reach; ++y)
            for (int x = int(c.x) - reach; x <= int(c.x) + reach; ++x) {
                if (x < 0 || y < 0 || x >= colour.cols || y >= colour.rows) continue;
                const double d2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
                double w = std::exp(-d2 / (2 * l.spot * l.spot));
                if (l.bloom_share > 0) w += l.bloom_share * std::exp(-d2 / (2 * l.bloom * l.bloom));
                colour(y, x) += glow * float(w);
            }
    }
    k.noise.create(colour.size());
    cv::RNG rng(uint64_t(scene_.seed) * 7919 + uint64_t(std::llround(t * 1000)));
    rng.fill(k.noise, cv::RNG::NORMAL, 0, scene_.noise);
    colour += k.noise;
    colour.convertTo(frame.camera, CV_8UC3);
    frame.truth = truth;
    return frame;
}

} // namespace bubbles::sensing
