// The bubble operations of paper section 6, each implemented once: the control protocol
// calls them today; the laser interface and the pie menu will call the same functions.
// Every operation validates its input and either applies completely or changes nothing,
// returning a one-line error.
#pragma once

#include "warp/curve_ops.hpp"
#include "warp/geometry.hpp"
#include "warp/warp.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bubbles {

class Server;
class Bubble;
enum class WindowFill;

using OpError = std::optional<std::string>; // none: done

class Operations {
public:
    explicit Operations(Server& server)
        : server_(server) {}

    // 6.1 warping
    // One freeform drag of S from L0 to Lt (table coordinates), committed (equation 5).
    OpError edit(uint32_t id, const warp::Vec2& L0, const warp::Vec2& Lt);
    // The same drag while it goes on: the bubble shows the shape equation 5 gives so far,
    // warped on a reduced grid as the paper does; nothing is committed, remembered or saved.
    // A drag whose shape would be invalid keeps the last preview. edit() commits from the
    // shape before the preview; end_preview() shows it again.
    OpError edit_preview(uint32_t id, const warp::Vec2& L0, const warp::Vec2& Lt);
    void end_preview(uint32_t id);
    // A new focus shape, in content coordinates.
    OpError set_shape(uint32_t id, const warp::Polygon& points);
    // Rectangle alignment: R moved, zoomed and turned around S (local frame, radians).
    OpError align(uint32_t id, const warp::Alignment& a);
    // Focus change: the content slides under S by (dx, dy) content pixels (equation 6).
    OpError focus(uint32_t id, const warp::Vec2& d);
    OpError set_vdelta(uint32_t id, double V_delta);
    OpError set_ddelta(uint32_t id, double D_delta);
    OpError set_mode(uint32_t id, const std::string& mode);

    // 6.2 arrangement
    // The centre of S goes to the table point (x, y).
    OpError move(uint32_t id, const warp::Vec2& to);
    // Turns the bubble by the angle (degrees) around the centre of S.
    OpError rotate(uint32_t id, double degrees);
    // Scales the bubble by the factor around the centre of S (the result stays in 0.1–10).
    OpError scale(uint32_t id, double factor);
    // Changes the bubble's aspect ratio (width / height) keeping its area: the client is
    // asked for a window of that shape, and the bubble follows when it commits one.
    OpError aspect(uint32_t id, double ratio);
    // Hands the bubble a velocity (table pixels per second) in the layout engine.
    OpError push(uint32_t id, const warp::Vec2& velocity);
    // Elastic bonds between the bubbles (two at least, all on the table); each leaves the
    // group it was in.
    OpError group(const std::vector<uint32_t>& ids);
    OpError ungroup(uint32_t id);
    // A user drags the bubble: its pose's translation follows (the layout engine does not
    // fight it and others give way); dropped, it keeps the drag's velocity.
    OpError drag(uint32_t id, const warp::Vec2& translation);
    OpError drop(uint32_t id);
    // A pinned bubble stays where it is; the others go round it.
    OpError pin(uint32_t id, bool pinned);
    OpError raise(uint32_t id);
    OpError lower(uint32_t id);

    // Plain view: the bubble shows its whole window unwarped (S its content rectangle,
    // upright, at scale 1, centred where S was) and comes to the front; done again, the
    // bubble goes back to its shape, warp and place.
    OpError plain(uint32_t id);
    // A window asks to be fullscreen or maximised (or neither): it is told so and given the
    // size of its output (or of the table less the panels), and shown plain, its corner at
    // that box's corner, on top; back to none, it gets its size, shape and place again.
    OpError fill(uint32_t id, WindowFill fill);

    // 6.3 cardinality
    // A second bubble showing the same content, its S centred at `at` (default: beside the
    // original); new_id is set to the clone's id.
    OpError clone(uint32_t id, const std::optional<warp::Vec2>& at, uint32_t& new_id);
    // Deletes the bubbles (all ids must exist, or none is deleted). A client whose last
    // bubble goes is asked to close, or kept hidden (the config's last-bubble).
    OpError remove(const std::vector<uint32_t>& ids);
    // Takes the bubbles off the table into the cut buffer (replacing what it held); their
    // clients keep running, hidden.
    OpError cut(const std::vector<uint32_t>& ids);
    // A bubble from a closed curve traced on the table: S is the curve, R its bounding box
    // enlarged by a tenth on every side, filled by the next unassigned content.
    OpError instantiate(const warp::Polygon& curve, uint32_t& new_id);
    // Puts a copy of every bubble in the cut buffer on the table, the first one's S centred
    // at `at` (default: where it was cut); may be done any number of times.
    OpError paste(const std::optional<warp::Vec2>& at, std::vector<uint32_t>& new_ids);

    // A light bubble (paper 4.2): colour 0xRRGGBB, intensity 0 to 1, its S centred at `at`
    // (default: where there is most room).
    OpError light_new(uint32_t rgb, double intensity, const std::optional<warp::Vec2>& at,
                      uint32_t& new_id);
    // Another colour or intensity for the light a bubble shows (and every bubble of it).
    OpError light_set(uint32_t id, std::optional<uint32_t> rgb, std::optional<double> intensity);
    // A laptop's desktop over VNC (paper 4.2): starts bubble-vnc for HOST[:PORT], which shows it
    // in a bubble of its own once it connects; the password, if the server wants one, is read
    // from password_file.
    OpError vnc_connect(const std::string& address, const std::string& password_file);
    // Calibrates the camera (paper 5.1): the Gray-code patterns are shown, the camera's
    // pictures decoded, the calibration written to path and used from then on.
    OpError sensing_calibrate(const std::string& path);

    // 6.4 application interface
    // The bubble shows the next content on the table (in stacking order) instead of its own.
    OpError cycle(uint32_t id);
    // Two bubbles exchange their contents; each keeps its place.
    OpError swap(uint32_t a, uint32_t b);

    // A stroke drawn on the bubble (table coordinates), kept in the content's coordinates
    // and shown on every bubble of that content. Points off the bubble are left out.
    OpError annotate(uint32_t id, const warp::Polygon& stroke, uint32_t rgb, double width);
    OpError clear_annotations(uint32_t id);

    // The table's obstacles: an image file stretched over the whole table, white where
    // bubbles may not be; or none.
    OpError load_obstacles(const std::string& path);
    OpError clear_obstacles();

    // The bubble's shape, warp and pose as they were before its last operation.
    OpError undo(uint32_t id);
    // A pointer's gesture (a drag that rotates, scales, aligns...) applies many small
    // operations; held, undo takes back the whole gesture.
    void hold_undo(uint32_t id, bool held);

private:
    // The bubble, or the error for an unknown id.
    Bubble* find(uint32_t id, OpError& error) const;
    // Runs an operation on the bubble with that id, or returns the error for an unknown one.
    template <typename F> OpError on(uint32_t id, F&& operation);
    OpError reshape(Bubble& b, const warp::BubbleGeometry& g, const warp::WarpParams& p);
    OpError repose(Bubble& b, const warp::Similarity& pose);
    // Plain view on or off, whatever else the bubble is.
    OpError toggle_plain(Bubble& b);

    Server& server_;
};

inline constexpr size_t max_shape_points = 10000;

} // namespace bubbles
