#include "painter.hpp"

namespace bubbles::render {

std::unique_ptr<Painter> Painter::create(wlr_renderer* renderer) {
    if (wlr_renderer_is_pixman(renderer)) return make_pixman_painter(renderer);
    if (wlr_renderer_is_gles2(renderer)) return make_gles2_painter(renderer);
    return nullptr;
}

} // namespace bubbles::render
