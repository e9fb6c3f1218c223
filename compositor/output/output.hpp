// One output (a projector, a monitor, a headless buffer): its own frame loop, since
// wlr_scene cannot draw meshes. Each frame repaints only the damaged region: background,
// the layers below, bubbles back to front, the layers above, cursors.
#pragma once

#include <ctime>

#include "compositor/bubble/bubble.hpp"
#include "compositor/render/painter.hpp"
#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"

#include <vector>

namespace bubbles {

class Server;

// What painting costs: wall time and the main thread's CPU time per frame drawn.
struct FrameStats {
    long frames = 0;
    double last_ms = 0, total_ms = 0;
    double last_cpu_ms = 0, total_cpu_ms = 0;
};

class Output {
public:
    Output(Server& server, wlr_output* output);
    ~Output();

    void damage_whole();
    void damage_table(const warp::Rect& table_box);
    // A content rectangle of a bubble, through its warp.
    void damage_content(const Bubble& bubble, const warp::Rect& content_rect);
    // Table → the output's pixels as it is seen (its transformed space: what damage, layer
    // surfaces and overlays are placed in, through wlroots' transform_matrix).
    warp::Similarity table_to_output() const;
    // Table → its buffer's pixels, where the bubble painters draw: the above turned by the
    // output's transform (a quarter turn or a half, mirrored when flipped).
    warp::Affine table_to_buffer() const;

    wlr_output* const wlr;
    // Output power (DPMS). Off, the output is disabled where its backend can do that, and
    // otherwise (headless, nested) shows black and draws nothing more; either way it keeps
    // its place in the table. False when the backend refuses.
    bool set_power(bool on);
    bool powered_off() const { return powered_off_; }
    const FrameStats& stats() const { return stats_; }
    // The next frames repaint the whole output; the statistics start again.
    void repaint_full(unsigned frames);

private:
    void render();
    // The stripes alone, for the camera (sensing-pattern interleaved).
    void render_pattern(const timespec& now);
    // A black frame for an output that cannot be disabled but is turned off.
    void render_blank();

    Server& server_;
    wlr_output_damage* damage_;
    Listener frame_, destroy_, mode_, commit_;
    void draw_bubbles(const pixman_region32_t& damage);
    // What the session shows over the background: panels, bubbles, popups, overlays.
    void draw_session(const pixman_region32_t& damage);
    // Locked: the locker's surface for this output (over the lock colour), and nothing else.
    void draw_lock(const pixman_region32_t& damage);
    // The bubble's main surface is opaque and covers its content rectangle.
    bool covers_its_content(const Bubble& bubble, wlr_surface* surface) const;
    // The surface's texture has no alpha, or the client declared the whole surface opaque.
    bool surface_is_opaque(wlr_surface* surface, wlr_texture* tex) const;

    // A bubble's mesh on this output and what it surely covers, kept while neither its warp,
    // its pose nor the output's place in the table changes.
    struct PlacedBubble {
        uint32_t id = 0;
        uint64_t generation = ~uint64_t(0);
        warp::Affine table_to_output;
        render::DrawMesh mesh;
        render::PixelBox solid, inscribed; // see occlusion.hpp
    };
    const PlacedBubble& placed(size_t k, const Bubble& bubble, const warp::Affine& table_to_out);
    std::vector<PlacedBubble> placed_; // in stacking order, storage kept between frames
    std::vector<render::SurfaceTexture> textures_;
    FrameStats stats_;
    unsigned full_frames_ = 0;
    bool powered_off_ = false;
    // Off by showing black (the backend keeps it enabled).
    bool blanked_ = false;
};

} // namespace bubbles
