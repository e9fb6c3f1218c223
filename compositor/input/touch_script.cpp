#include "touch_script.hpp"

#include "compositor/input/inert_impls.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/server.hpp"
#include "compositor/util/event_time.hpp"
#include "compositor/util/timed_rows.hpp"

#include <cmath>

namespace bubbles {

TouchScript::TouchScript(Server& server)
    : server_(server)
    , player_(std::make_unique<ScriptPlayer<Row>>(
          server.loop, [this](std::span<const Row> rows) { play_frame(rows); },
          // The script is over: a finger it left down is lifted.
          [this] { lift_all(event_time_msec()); })) {
    wlr_input_device_init(&parts_.device, WLR_INPUT_DEVICE_TOUCH, &inert_device_impl,
                          "touch-script", 0, 0);
    wlr_touch_init(&parts_.touch, &inert_touch_impl);
    parts_.device.touch = &parts_.touch;
    server_.seat->add_input(&parts_.device);
}

TouchScript::~TouchScript() {
    player_.reset();
    wlr_input_device_destroy(&parts_.device);
}

std::string TouchScript::play(const std::string& path) {
    std::vector<TimedRow> read;
    if (std::string error = read_timed_rows(path, "t_ms,touch,x,y,down", read); !error.empty())
        return error;
    std::vector<Row> rows;
    for (const TimedRow& r : read) {
        const auto& v = r.value;
        const auto where = path + ":" + std::to_string(r.line) + ": ";
        if (v[1] < 0 || v[1] > 15 || v[1] != std::floor(v[1]))
            return where + "touch must be a whole number from 0 to 15";
        if (v[4] != 0 && v[4] != 1) return where + "down must be 0 or 1";
        rows.push_back({v[0], int32_t(v[1]), {v[2], v[3]}, v[4] == 1});
    }
    lift_all(event_time_msec());
    player_->play(std::move(rows));
    return "";
}

void TouchScript::emit_down_or_motion(int32_t touch, const warp::Vec2& at, bool down,
                                      uint32_t time_msec) {
    const warp::Rect box = server_.table_box();
    const double x = (at.x() - box.x0) / box.width(), y = (at.y() - box.y0) / box.height();
    if (down) {
        wlr_event_touch_down event{&parts_.device, time_msec, touch, x, y};
        wl_signal_emit(&parts_.touch.events.down, &event);
    } else {
        wlr_event_touch_motion event{&parts_.device, time_msec, touch, x, y};
        wl_signal_emit(&parts_.touch.events.motion, &event);
    }
}

void TouchScript::lift_all(uint32_t time_msec) {
    if (down_.empty()) return;
    for (const auto& [touch, on] : down_) {
        wlr_event_touch_up event{&parts_.device, time_msec, touch};
        wl_signal_emit(&parts_.touch.events.up, &event);
    }
    down_.clear();
    wl_signal_emit(&parts_.touch.events.frame, nullptr);
}

void TouchScript::play_frame(std::span<const Row> rows) {
    const uint32_t time_msec = event_time_msec();
    for (const Row& r : rows) {
        const bool was_down = down_.count(r.touch) > 0;
        if (r.down) {
            emit_down_or_motion(r.touch, r.at, !was_down, time_msec);
            down_[r.touch] = true;
        } else if (was_down) {
            wlr_event_touch_up event{&parts_.device, time_msec, r.touch};
            wl_signal_emit(&parts_.touch.events.up, &event);
            down_.erase(r.touch);
        }
    }
    wl_signal_emit(&parts_.touch.events.frame, nullptr);
}

} // namespace bubbles
