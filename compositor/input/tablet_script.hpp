// A scripted pen (`bubblectl tablet play`): a drawing tablet of the compositor's own making,
// handed to the seat like a libinput one, whose pen follows a script of rows
// `t_ms,x,y,near,tip,pressure` (a table point; near 1 while the pen is over the tablet,
// tip 1 while it touches, pressure 0 to 1). For tests and demos: the pen takes the path
// every pen takes, tablet-v2 to the windows that speak it and the pointer to the rest.
#pragma once

#include "compositor/util/script_player.hpp"
#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

#include <memory>
#include <string>
#include <vector>

namespace bubbles {

class Server;

class TabletScript {
public:
    explicit TabletScript(Server& server);
    ~TabletScript();
    TabletScript(const TabletScript&) = delete;
    TabletScript& operator=(const TabletScript&) = delete;

    // Plays the file; empty, or its first bad row (file and line) with nothing played. A
    // pen the script leaves near stays there, touching or not, until the next script.
    std::string play(const std::string& path);
    size_t rows() const { return player_->rows().size(); }
    double duration_ms() const { return player_->duration_ms(); }

private:
    struct Row {
        double t_ms;
        warp::Vec2 at;
        bool near, tip;
        double pressure;
    };
    void apply(const Row& row, uint32_t time_msec);

    Server& server_;
    // wlroots frees none of the parts: they are this object's, and the destroy hooks do
    // nothing.
    struct Parts {
        wlr_input_device device;
        wlr_tablet tablet;
        wlr_tablet_tool pen;
        char name[20] = "bubbles pen tablet"; // what tablet-v2 tells the windows
    } parts_{};
    bool near_ = false, tip_ = false;
    std::unique_ptr<ScriptPlayer<Row>> player_;
};

} // namespace bubbles
