// Laser pointers as pointer devices (paper 6): each laser track the sensing thread reports,
// and each laser of a script (`bubblectl laser play`), drives a LaserDevice of its own,
// attached to the main seat's cursor (laser-seats shared) or to a seat of its own
// (laser-seats own). Lasers are numbered from 1 in the order they first appear; a track
// keeps its laser while it lives, and a laser whose track is gone lets go of its button.
// Each laser's spot is drawn on the table in its own colour, above everything but cursors.
#pragma once

#include "compositor/input/laser_device.hpp"
#include "compositor/input/laser_seat.hpp"
#include "compositor/util/script_player.hpp"
#include "warp/geometry.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bubbles {

class Server;
class Output;

// Where one laser points now: table coordinates, and its trigger.
struct LaserPoint {
    int track = 0; // the tracker's id, or the script's laser number
    warp::Vec2 at{0, 0};
    bool button = false;
};

class LaserPointers {
public:
    enum class Source { camera, script };
    explicit LaserPointers(Server& server);
    ~LaserPointers();
    LaserPointers(const LaserPointers&) = delete;
    LaserPointers& operator=(const LaserPointers&) = delete;

    // Follows the configuration (laser-seats): a change makes every laser's device anew.
    void configure();
    // Every laser of one source in one frame: those not among them are gone. arrived is when
    // the camera frame came, for the latency figures.
    void apply(Source source, const std::vector<LaserPoint>& points,
               std::optional<std::chrono::steady_clock::time_point> arrived = std::nullopt);
    // Plays a script of rows `t_ms,laser,x,y,button` through the same devices; empty, or the
    // error (file and line) with nothing played.
    std::string play(const std::string& path);
    nlohmann::json status() const;
    // Whether the device is one of the lasers'.
    bool owns(const wlr_input_device* device) const;
    // Before an output's frame is rendered: the spots' textures.
    void prepare();
    // The lasers' spots, where the damage is.
    void render(Output& output, const pixman_region32_t& damage);

private:
    struct Laser {
        int number = 0;
        Source source = Source::camera;
        int track = 0;
        bool present = false, button = false;
        warp::Vec2 at{0, 0};
        std::unique_ptr<LaserDevice> device;
        std::unique_ptr<LaserSeat> seat; // laser-seats own
    };
    Laser& laser_for(Source source, int track);
    void damage_spot(const warp::Vec2& at);

    Server& server_;
    bool own_seats_ = false;
    std::vector<std::unique_ptr<Laser>> lasers_;
    uint64_t events_ = 0, clicks_ = 0;
    std::deque<double> latencies_ms_; // the newest, camera frame to injected event
    // The script being played.
    struct Row {
        double t_ms;
        int laser;
        warp::Vec2 at;
        bool button;
    };
    // The rows of one time: one frame of the scripted lasers.
    void play_frame(std::span<const Row> rows);
    std::string script_path_;
    std::unique_ptr<ScriptPlayer<Row>> script_;
    std::vector<wlr_texture*> spots_; // one per laser colour, made on first use
};

} // namespace bubbles
