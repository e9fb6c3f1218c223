// A scripted touch screen (`bubblectl touch play`): a touch device of the compositor's own
// making, handed to the seat like a libinput one, whose touch points follow a script of rows
// `t_ms,touch,x,y,down` (table coordinates; down 1 while the finger is on the table). The
// points take the path every touch takes: the interaction modes first, then the apps.
#pragma once

#include "compositor/util/script_player.hpp"
#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bubbles {

class Server;

class TouchScript {
public:
    explicit TouchScript(Server& server);
    ~TouchScript();
    TouchScript(const TouchScript&) = delete;
    TouchScript& operator=(const TouchScript&) = delete;

    // Plays the file; empty, or its first bad row (file and line) with nothing played. A
    // script still playing stops first, its fingers lifted.
    std::string play(const std::string& path);
    size_t rows() const { return player_->rows().size(); }
    double duration_ms() const { return player_->duration_ms(); }

private:
    struct Row {
        double t_ms;
        int32_t touch;
        warp::Vec2 at;
        bool down;
    };
    // The rows of one time: one frame of the touch screen.
    void play_frame(std::span<const Row> rows);
    void lift_all(uint32_t time_msec);
    // Table point to the 0..1 a touch screen gives over the output layout.
    void emit_down_or_motion(int32_t touch, const warp::Vec2& at, bool down, uint32_t time_msec);

    Server& server_;
    // wlroots frees neither part: they are this object's (inert_impls).
    struct Parts {
        wlr_input_device device;
        wlr_touch touch;
    } parts_{};
    std::map<int32_t, bool> down_; // the fingers on the table now
    std::unique_ptr<ScriptPlayer<Row>> player_;
};

} // namespace bubbles
