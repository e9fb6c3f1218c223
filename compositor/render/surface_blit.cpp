#include "surface_blit.hpp"

namespace bubbles::render {

void SurfaceBlit::draw(wlr_surface* surface, int sx, int sy, void* blit) {
    const auto* b = static_cast<const SurfaceBlit*>(blit);
    wlr_texture* tex = wlr_surface_get_texture(surface);
    if (!tex) return;
    wlr_box box{static_cast<int>(b->origin.x() + sx * b->scale),
                static_cast<int>(b->origin.y() + sy * b->scale),
                static_cast<int>(surface->current.width * b->scale),
                static_cast<int>(surface->current.height * b->scale)};
    float matrix[9];
    wlr_matrix_project_box(matrix, &box, WL_OUTPUT_TRANSFORM_NORMAL, 0,
                           b->output->transform_matrix);
    int n = 0;
    const pixman_box32_t* rects =
        pixman_region32_rectangles(const_cast<pixman_region32_t*>(b->damage), &n);
    for (int i = 0; i < n; ++i) {
        wlr_box clip{rects[i].x1, rects[i].y1, rects[i].x2 - rects[i].x1,
                     rects[i].y2 - rects[i].y1};
        wlr_renderer_scissor(b->renderer, &clip);
        wlr_render_texture_with_matrix(b->renderer, tex, matrix, 1.0f);
    }
    wlr_renderer_scissor(b->renderer, nullptr);
}

} // namespace bubbles::render
