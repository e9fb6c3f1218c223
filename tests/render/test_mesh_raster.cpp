// The CPU painter's rasteriser: exact copies inside S, no seams or double-drawn pixels
// between triangles, filtering where the map is not a whole-pixel translation, clipping, and
// premultiplied blending.
#include "compositor/render/mesh_raster.hpp"
#include "compositor/render/occlusion.hpp"
#include "warp/shape.hpp"
#include "warp/warp.hpp"

#include <gtest/gtest.h>

#include <random>

namespace bubbles::render {
namespace {

struct Buffer {
    std::vector<uint32_t> pixels;
    Image32 image;
    Buffer(int w, int h, uint32_t fill = 0xff000000u, bool opaque = false)
        : pixels(static_cast<size_t>(w) * h, fill) {
        image = {pixels.data(), w, h, w, opaque};
    }
    uint32_t at(int x, int y) const { return pixels[static_cast<size_t>(y) * image.width + x]; }
};

// A W×H grid over R whose warped points are the content points moved by f.
template <typename F> warp::WarpMesh grid_mesh(const warp::Rect& R, int W, int H, F f) {
    std::vector<warp::Vec2> warped;
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            const warp::Vec2 c(R.x0 + R.width() * i / (W - 1), R.y0 + R.height() * j / (H - 1));
            warped.push_back(f(c, i, j));
        }
    return warp::WarpMesh(W, H, R, warped);
}

Buffer pattern(int w, int h) {
    Buffer b(w, h, 0, true);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            b.pixels[static_cast<size_t>(y) * w + x] =
                0xff000000u | static_cast<uint32_t>(x * 7 % 256) << 16 |
                static_cast<uint32_t>(y * 5 % 256) << 8 | static_cast<uint32_t>((x + y) % 256);
    return b;
}

TEST(MeshRaster, AnUndistortedMeshCopiesEveryPixelExactly) {
    const Buffer src = pattern(200, 120);
    const auto mesh = grid_mesh(warp::Rect::from_size(200, 120), 11, 7,
                                [](const warp::Vec2& c, int, int) { return c; });
    DrawMesh draw;
    warp::Similarity place;
    place.translation = {37, 21};
    draw.build(mesh, place);
    Buffer dst(320, 200);
    const RasterStats st = draw_mesh(draw, {&src.image, 0, 0, 1, 1}, dst.image, {0, 0, 320, 200});
    EXPECT_EQ(st.pixels, 200 * 120);
    EXPECT_EQ(st.copied_pixels, 200 * 120) << "the inside of S is copied, not filtered";
    for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 200; ++x)
            ASSERT_EQ(dst.at(x + 37, y + 21), src.at(x, y)) << x << "," << y;
    EXPECT_EQ(dst.at(36, 21), 0xff000000u);
    EXPECT_EQ(dst.at(237, 21), 0xff000000u);
}

// Pixel centres inside a polygon (even-odd), for counting coverage.
long centres_inside(const warp::Polygon& poly, int w, int h) {
    long n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (warp::polygon_contains(poly, {x + 0.5, y + 0.5})) ++n;
    return n;
}

TEST(MeshRaster, NeighbouringTrianglesLeaveNoSeamAndOverlapNowhere) {
    const Buffer src = pattern(300, 200);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-6.3, 6.3);
    const auto mesh =
        grid_mesh(warp::Rect::from_size(300, 200), 16, 11, [&](const warp::Vec2& c, int i, int j) {
            if (i == 0 || j == 0 || i == 15 || j == 10)
                return warp::Vec2(c + warp::Vec2(10.25, 10.75));
            return warp::Vec2(c + warp::Vec2(10.25 + jitter(rng), 10.75 + jitter(rng)));
        });
    ASSERT_EQ(mesh.flipped_triangles(), 0);
    DrawMesh draw;
    draw.build(mesh, {});
    Buffer dst(330, 230);
    const RasterStats st = draw_mesh(draw, {&src.image, 0, 0, 1, 1}, dst.image, {0, 0, 330, 230});
    // Every pixel centre inside the outline is written once: a seam would lose some, an
    // overlap would count some twice.
    EXPECT_EQ(st.pixels, centres_inside(mesh.outline(), 330, 230));
}

// An undistorted middle (copied a run of cells at a time) inside a distorted ring (drawn
// triangle by triangle), as in every bubble: 300×200 content moved by (13, 9), cells of 20.
warp::WarpMesh middle_in_a_ring() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-4.1, 4.1);
    return grid_mesh(warp::Rect::from_size(300, 200), 16, 11,
                     [&](const warp::Vec2& c, int i, int j) {
                         const bool middle = i >= 4 && i <= 11 && j >= 3 && j <= 7;
                         const bool border = i == 0 || j == 0 || i == 15 || j == 10;
                         if (middle || border) return warp::Vec2(c + warp::Vec2(13, 9));
                         return warp::Vec2(c + warp::Vec2(13 + jitter(rng), 9 + jitter(rng)));
                     });
}

TEST(MeshRaster, CopiedCellsAndFilteredTrianglesMeetWithoutSeams) {
    const Buffer src = pattern(300, 200);
    const auto mesh = middle_in_a_ring();
    DrawMesh draw;
    draw.build(mesh, {});
    Buffer dst(330, 230);
    const RasterStats st = draw_mesh(draw, {&src.image, 0, 0, 1, 1}, dst.image, {0, 0, 330, 230});
    EXPECT_EQ(st.pixels, centres_inside(mesh.outline(), 330, 230));
    EXPECT_GE(st.copied_pixels, 7 * 20 * 4 * 20) << "the undistorted middle is copied";
    // The copied middle shows the source pixel for pixel.
    for (int y = 3 * 20 + 9; y < 7 * 20 + 9; ++y)
        for (int x = 4 * 20 + 13; x < 11 * 20 + 13; ++x)
            ASSERT_EQ(dst.at(x, y), src.at(x - 13, y - 9)) << x << "," << y;
}

// A ceiling or rear projector: the output's buffer is the table turned or mirrored. The inside
// of S is still copied pixel for pixel (read backwards or down a column), and the picture is
// the normal one moved pixel for pixel, ring and all.
TEST(MeshRaster, ATurnedOrMirroredOutputStillCopiesSAndShowsTheSamePicture) {
    const Buffer src = pattern(300, 200);
    const auto mesh = middle_in_a_ring();
    constexpr int w = 330, h = 230;
    DrawMesh normal_mesh;
    normal_mesh.build(mesh, {});
    Buffer normal(w, h);
    const RasterStats normal_stats =
        draw_mesh(normal_mesh, {&src.image, 0, 0, 1, 1}, normal.image, {0, 0, w, h});

    // The eight output transforms: the four turns, each also mirrored.
    const std::array<std::array<double, 4>, 8> turns = {{{1, 0, 0, 1},
                                                         {0, -1, 1, 0},
                                                         {-1, 0, 0, -1},
                                                         {0, 1, -1, 0},
                                                         {-1, 0, 0, 1},
                                                         {0, 1, 1, 0},
                                                         {1, 0, 0, -1},
                                                         {0, -1, -1, 0}}};
    for (const auto& m : turns) {
        Eigen::Matrix2d linear;
        linear << m[0], m[1], m[2], m[3];
        // Placed so that the whole w×h table lands in the buffer.
        const warp::Vec2 far = linear * warp::Vec2(w, h);
        const warp::Vec2 corner(-std::min(0.0, far.x()), -std::min(0.0, far.y()));
        const warp::Affine to_buffer(linear, corner);
        const int bw = std::abs(static_cast<int>(far.x())),
                  bh = std::abs(static_cast<int>(far.y()));
        SCOPED_TRACE(testing::Message()
                     << "transform " << m[0] << "," << m[1] << "," << m[2] << "," << m[3]);
        DrawMesh turned_mesh;
        turned_mesh.build(mesh, to_buffer);
        Buffer turned(bw, bh);
        const RasterStats st =
            draw_mesh(turned_mesh, {&src.image, 0, 0, 1, 1}, turned.image, {0, 0, bw, bh});
        EXPECT_EQ(st.pixels, normal_stats.pixels);
        EXPECT_EQ(st.copied_pixels, normal_stats.copied_pixels)
            << "the inside of S is copied, not filtered";
        // The same pixels, copied ones exactly; filtered ones walk their rows the other way,
        // so the fixed-point sample position may round the other way: a step of the filter.
        long differ = 0, copied_differ = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const warp::Vec2 at = to_buffer.apply({x + 0.5, y + 0.5});
                const uint32_t got = turned.at(static_cast<int>(at.x()), static_cast<int>(at.y()));
                const uint32_t want = normal.at(x, y);
                int worst = 0;
                for (int shift : {0, 8, 16, 24})
                    worst = std::max(worst, std::abs(static_cast<int>((got >> shift) & 0xff) -
                                                     static_cast<int>((want >> shift) & 0xff)));
                differ += worst > 2;
                const bool in_middle =
                    x >= 4 * 20 + 13 && x < 11 * 20 + 13 && y >= 3 * 20 + 9 && y < 7 * 20 + 9;
                copied_differ += in_middle && got != want;
            }
        EXPECT_EQ(differ, 0);
        EXPECT_EQ(copied_differ, 0);
        // What an opaque bubble hides below it is the same box, turned.
        const PixelBox solid = solid_box(normal_mesh), turned_solid = solid_box(turned_mesh);
        const warp::Vec2 a = to_buffer.apply({solid.x0, solid.y0}),
                         b = to_buffer.apply({solid.x1, solid.y1});
        EXPECT_EQ(turned_solid.x0, static_cast<int>(std::min(a.x(), b.x())));
        EXPECT_EQ(turned_solid.y0, static_cast<int>(std::min(a.y(), b.y())));
        EXPECT_EQ(turned_solid.x1, static_cast<int>(std::max(a.x(), b.x())));
        EXPECT_EQ(turned_solid.y1, static_cast<int>(std::max(a.y(), b.y())));
        EXPECT_FALSE(solid.empty());
    }
}

TEST(MeshRaster, HalfPixelOffsetsAreFilteredBilinearly) {
    Buffer src(4, 1, 0, true);
    src.pixels = {0xff000000u, 0xffc8c8c8u, 0xff000000u, 0xffc8c8c8u};
    src.image.data = src.pixels.data();
    const auto mesh = grid_mesh(warp::Rect::from_size(4, 1), 2, 2,
                                [](const warp::Vec2& c, int, int) { return c; });
    DrawMesh draw;
    warp::Similarity place;
    place.translation = {0.5, 0};
    draw.build(mesh, place);
    Buffer dst(6, 1);
    draw_mesh(draw, {&src.image, 0, 0, 1, 1}, dst.image, {0, 0, 6, 1});
    // Pixel 1's centre samples halfway between source pixels 0 and 1.
    EXPECT_NEAR(static_cast<int>(dst.at(1, 0) & 0xff), 100, 1);
    EXPECT_NEAR(static_cast<int>(dst.at(2, 0) & 0xff), 100, 1);
}

TEST(MeshRaster, DrawingStaysInsideTheClip) {
    const Buffer src = pattern(100, 100);
    const auto mesh = grid_mesh(warp::Rect::from_size(100, 100), 5, 5,
                                [](const warp::Vec2& c, int, int) { return c; });
    DrawMesh draw;
    draw.build(mesh, {});
    Buffer dst(100, 100, 0xff123456u);
    const RasterStats st = draw_mesh(draw, {&src.image, 0, 0, 1, 1}, dst.image, {20, 30, 50, 45});
    EXPECT_EQ(st.pixels, 30 * 15);
    EXPECT_EQ(dst.at(19, 35), 0xff123456u);
    EXPECT_EQ(dst.at(50, 35), 0xff123456u);
    EXPECT_EQ(dst.at(25, 29), 0xff123456u);
    EXPECT_EQ(dst.at(25, 30), src.at(25, 30));
}

TEST(MeshRaster, TranslucentContentBlendsOverWhatIsBelow) {
    Buffer src(2, 2, 0x80400000u); // half-transparent, premultiplied dark red
    const auto mesh = grid_mesh(warp::Rect::from_size(2, 2), 2, 2,
                                [](const warp::Vec2& c, int, int) { return c; });
    DrawMesh draw;
    draw.build(mesh, {});
    Buffer dst(2, 2, 0xff0000c8u);
    draw_mesh(draw, {&src.image, 0, 0, 1, 1}, dst.image, {0, 0, 2, 2});
    const uint32_t p = dst.at(0, 0);
    EXPECT_EQ(p >> 24, 0xffu);
    EXPECT_EQ((p >> 16) & 0xff, 0x40u);
    EXPECT_NEAR(static_cast<int>(p & 0xff), 0xc8 * 127 / 255, 1);
}

TEST(MeshRaster, ASubsurfaceSamplesOnlyItsOwnRectangle) {
    Buffer sub(20, 10, 0xff00ff00u, true);
    const auto mesh = grid_mesh(warp::Rect::from_size(100, 100), 6, 6,
                                [](const warp::Vec2& c, int, int) { return c; });
    DrawMesh draw;
    draw.build(mesh, {});
    Buffer dst(100, 100);
    const RasterStats st = draw_mesh(draw, {&sub.image, 30, 40, 1, 1}, dst.image, {0, 0, 100, 100});
    EXPECT_EQ(st.pixels, 20 * 10);
    EXPECT_EQ(dst.at(30, 40), 0xff00ff00u);
    EXPECT_EQ(dst.at(49, 49), 0xff00ff00u);
    EXPECT_EQ(dst.at(50, 49), 0xff000000u);
    EXPECT_EQ(dst.at(29, 40), 0xff000000u);
}

TEST(MeshRaster, ContentDamageMapsToTheOutputPixelsItCanReach) {
    const warp::Rect R = warp::Rect::from_size(400, 300);
    warp::Warper warper;
    auto w = warper.compute(warp::demo_shape("kidney", R), R, {});
    ASSERT_TRUE(w);
    warp::Similarity place;
    place.translation = {100, 50};
    const warp::Rect damage{40, 30, 90, 70};
    const PixelBox box = damage_through_warp(w->mesh, place, damage);
    for (double y = damage.y0; y <= damage.y1; y += 2.5)
        for (double x = damage.x0; x <= damage.x1; x += 2.5) {
            const auto uv = w->mesh.forward({x, y});
            ASSERT_TRUE(uv);
            const warp::Vec2 out = place.apply(*uv);
            EXPECT_TRUE(out.x() >= box.x0 && out.x() <= box.x1 && out.y() >= box.y0 &&
                        out.y() <= box.y1)
                << x << "," << y << " lands outside the damage box";
        }
    EXPECT_LT((box.x1 - box.x0) * (box.y1 - box.y0), 400 * 300 / 4)
        << "the damage box is far too large";
}

// The default warp of an 800×600 bubble with a demo focus shape, placed on the output.
DrawMesh demo_bubble(const char* shape, const warp::Vec2& at) {
    const warp::Rect R = warp::Rect::from_size(800, 600);
    warp::Warper warper;
    auto w = warper.compute(warp::demo_shape(shape, R), R, {});
    EXPECT_TRUE(w) << shape;
    DrawMesh draw;
    if (!w) return draw;
    warp::Similarity place;
    place.translation = at;
    draw.build(w->mesh, place);
    return draw;
}

TEST(Occlusion, TheSolidBoxIsInsideTheCopiedPixels) {
    for (const char* name : {"blob", "kidney", "star"}) {
        const DrawMesh draw = demo_bubble(name, {211, 97});
        const PixelBox solid = solid_box(draw);
        ASSERT_FALSE(solid.empty()) << name;
        // Every pixel of the box is written by the copy of the content, and shows exactly
        // the content pixel: nothing drawn beneath it can show through.
        Buffer src = pattern(800, 600);
        Buffer dst(1100, 800, 0xff0000ffu);
        draw_mesh(draw, {&src.image, 0, 0, 1, 1}, dst.image, {0, 0, 1100, 800});
        for (int y = solid.y0; y < solid.y1; ++y)
            for (int x = solid.x0; x < solid.x1; ++x)
                ASSERT_EQ(dst.at(x, y), src.at(x - 211, y - 97)) << name << " " << x << "," << y;
        const long area = long(solid.x1 - solid.x0) * (solid.y1 - solid.y0);
        EXPECT_GT(area, 800L * 600 / 10) << name << ": the box is much smaller than S";
    }
}

TEST(Occlusion, TheInscribedBoxIsWrittenEverywhereByOpaqueContent) {
    for (const char* name : {"blob", "kidney", "star"}) {
        const DrawMesh draw = demo_bubble(name, {150.25, 80.5});
        const PixelBox box = inscribed_box(draw, {0, 0, 1100, 800});
        ASSERT_FALSE(box.empty()) << name;
        // Opaque content into a frame of a colour the content never has: no pixel of the box
        // keeps that colour.
        Buffer src = pattern(800, 600);
        for (auto& p : src.pixels) p |= 0x01000000u;
        Buffer dst(1100, 800, 0x00ff00ffu);
        draw_mesh(draw, {&src.image, 0, 0, 1, 1}, dst.image, {0, 0, 1100, 800});
        for (int y = box.y0; y < box.y1; ++y)
            for (int x = box.x0; x < box.x1; ++x)
                ASSERT_NE(dst.at(x, y), 0x00ff00ffu) << name << " " << x << "," << y;
        // And it is much of the bubble: more than the undistorted box.
        const auto area = [](const PixelBox& b) { return long(b.x1 - b.x0) * (b.y1 - b.y0); };
        EXPECT_GE(area(box), area(solid_box(draw))) << name;
    }
}

TEST(Occlusion, TheInscribedBoxOfABubbleLargerThanTheViewIsWithinTheView) {
    // The same bubble seen through a window of the frame: the box stays inside the window,
    // and inside what the whole frame's box allows where the window holds all of that.
    const DrawMesh draw = demo_bubble("blob", {150.25, 80.5});
    const PixelBox whole = inscribed_box(draw, {0, 0, 1100, 800});
    const PixelBox view{300, 200, 700, 500};
    const PixelBox part = inscribed_box(draw, view);
    ASSERT_FALSE(part.empty());
    EXPECT_EQ(part.intersect(view).x0, part.x0);
    EXPECT_EQ(part.intersect(view).x1, part.x1);
    EXPECT_EQ(part.intersect(view).y0, part.y0);
    EXPECT_EQ(part.intersect(view).y1, part.y1);
    // The view lies inside the bubble's outline: the box is the view less its margin.
    EXPECT_GE(long(part.x1 - part.x0) * (part.y1 - part.y0), 380L * 280);
    EXPECT_TRUE(inscribed_box(draw, {2000, 2000, 2100, 2100}).empty());
    EXPECT_FALSE(whole.empty());
}

TEST(Occlusion, ADistortedMeshHasNoSolidBox) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-2.3, 2.3);
    const auto mesh =
        grid_mesh(warp::Rect::from_size(100, 100), 6, 6, [&](const warp::Vec2& c, int, int) {
            return warp::Vec2(c + warp::Vec2(jitter(rng), jitter(rng)));
        });
    DrawMesh draw;
    draw.build(mesh, {});
    EXPECT_TRUE(solid_box(draw).empty());
}

} // namespace
} // namespace bubbles::render
