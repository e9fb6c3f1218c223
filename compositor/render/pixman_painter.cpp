// The CPU painter: the mesh rasteriser writing straight into the pixman renderer's target.
#include "mesh_raster.hpp"
#include "painter.hpp"

namespace bubbles::render {

namespace {

bool is_argb32(pixman_format_code_t f) {
    return f == PIXMAN_a8r8g8b8 || f == PIXMAN_x8r8g8b8;
}

Image32 image_of(pixman_image_t* image) {
    Image32 out;
    out.data = pixman_image_get_data(image);
    out.width = pixman_image_get_width(image);
    out.height = pixman_image_get_height(image);
    out.stride = pixman_image_get_stride(image) / 4;
    out.opaque = pixman_image_get_format(image) == PIXMAN_x8r8g8b8;
    return out;
}

class PixmanPainter final : public Painter {
public:
    explicit PixmanPainter(wlr_renderer* renderer)
        : renderer_(renderer) {}
    ~PixmanPainter() override {
        if (scratch_) pixman_image_unref(scratch_);
    }
    const char* name() const override { return "pixman"; }

    void begin_frame(wlr_output*) override {
        target_ = wlr_pixman_renderer_get_current_image(renderer_);
        usable_ = target_ && is_argb32(pixman_image_get_format(target_));
        if (target_ && !usable_ && !warned_) {
            wlr_log(WLR_ERROR,
                    "pixman painter: output format %#x is not 32-bit ARGB; bubbles are not drawn",
                    static_cast<unsigned>(pixman_image_get_format(target_)));
            warned_ = true;
        }
    }

    void draw_bubble(const DrawMesh& mesh, std::span<const SurfaceTexture> surfaces,
                     const pixman_region32_t& damage) override {
        if (!usable_) return;
        Image32 dst = image_of(target_);
        int n = 0;
        const pixman_box32_t* rects =
            pixman_region32_rectangles(const_cast<pixman_region32_t*>(&damage), &n);
        for (const SurfaceTexture& surface : surfaces) {
            if (!surface.texture || !wlr_texture_is_pixman(surface.texture)) continue;
            pixman_image_t* image = wlr_pixman_texture_get_image(surface.texture);
            if (!image) continue;
            Image32 src = source_image(image);
            src.opaque = src.opaque || surface.opaque;
            MeshSource source{&src, surface.x, surface.y, 1, 1};
            if (surface.width > 0 && surface.height > 0) {
                source.scale_x = src.width / surface.width;
                source.scale_y = src.height / surface.height;
            }
            for (int i = 0; i < n; ++i)
                draw_mesh(mesh, source, dst, {rects[i].x1, rects[i].y1, rects[i].x2, rects[i].y2});
        }
    }

    void end_frame() override { target_ = nullptr; }
    bool opaque_format(wlr_texture* texture) const override {
        if (!texture || !wlr_texture_is_pixman(texture)) return false;
        pixman_image_t* image = wlr_pixman_texture_get_image(texture);
        return image && pixman_image_get_format(image) == PIXMAN_x8r8g8b8;
    }

private:
    // Clients may hand in any shm format pixman knows; the rasteriser reads 32-bit ARGB, so
    // other formats are converted into a scratch image first.
    Image32 source_image(pixman_image_t* image) {
        if (is_argb32(pixman_image_get_format(image))) return image_of(image);
        const int w = pixman_image_get_width(image), h = pixman_image_get_height(image);
        if (!scratch_ || pixman_image_get_width(scratch_) != w ||
            pixman_image_get_height(scratch_) != h) {
            if (scratch_) pixman_image_unref(scratch_);
            scratch_ = pixman_image_create_bits(PIXMAN_a8r8g8b8, w, h, nullptr, 0);
        }
        pixman_image_composite32(PIXMAN_OP_SRC, image, nullptr, scratch_, 0, 0, 0, 0, 0, 0, w, h);
        return image_of(scratch_);
    }

    wlr_renderer* renderer_;
    pixman_image_t* target_ = nullptr;
    pixman_image_t* scratch_ = nullptr;
    bool usable_ = false;
    bool warned_ = false;
};

} // namespace

std::unique_ptr<Painter> make_pixman_painter(wlr_renderer* renderer) {
    return std::make_unique<PixmanPainter>(renderer);
}

} // namespace bubbles::render
