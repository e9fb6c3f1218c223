// Draws warped bubbles with whichever renderer wlroots made. Backgrounds, layer-shell
// surfaces and cursors go through wlroots' own rendering calls, which both renderers
// implement; only the textured mesh needs a painter of its own.
#pragma once

#include "compositor/wlr.hpp"
#include "draw_mesh.hpp"

#include <memory>
#include <span>

namespace bubbles::render {

// One surface of a bubble's tree: its texture and where it sits in the content frame.
struct SurfaceTexture {
    wlr_texture* texture = nullptr;
    double x = 0, y = 0;          // content coordinates of the surface's top-left corner
    double width = 0, height = 0; // surface size in content pixels
    // The client declared the whole surface opaque (wl_surface.set_opaque_region): its
    // alpha channel can be ignored, and the content is copied rather than blended.
    bool opaque = false;
};

class Painter {
public:
    virtual ~Painter() = default;
    virtual const char* name() const = 0;
    // Between wlr_renderer_begin and wlr_renderer_end of an output's frame.
    virtual void begin_frame(wlr_output* output) = 0;
    // Draws the mesh once per surface (back to front), limited to the damaged region, in
    // output buffer coordinates.
    virtual void draw_bubble(const DrawMesh& mesh, std::span<const SurfaceTexture> surfaces,
                             const pixman_region32_t& damage) = 0;
    virtual void end_frame() = 0;
    // Whether the texture's format has no alpha (every pixel is opaque).
    virtual bool opaque_format(wlr_texture* texture) const = 0;

    // The painter for the renderer wlroots picked; null when it is neither pixman nor GLES2.
    static std::unique_ptr<Painter> create(wlr_renderer* renderer);
};

std::unique_ptr<Painter> make_pixman_painter(wlr_renderer* renderer);
std::unique_ptr<Painter> make_gles2_painter(wlr_renderer* renderer);

} // namespace bubbles::render
