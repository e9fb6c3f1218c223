// render-bench [--json] [--transform NAME]: the CPU painter alone, on the scene of the
// compositor benchmark: 8 bubbles of 800x600 (the default blob focus shape) drawn into a
// 1920x1080 frame, without wlroots. Prints milliseconds per full frame and per bubble, and how
// many pixels took the copying and the filtering path. --transform draws the frame for an
// output of that transform (90, 180, 270, flipped, flipped-90, flipped-180, flipped-270: a
// portrait monitor, a ceiling or a rear projector), whose buffer is the table turned or
// mirrored.
#include "compositor/render/mesh_raster.hpp"
#include "warp/shape.hpp"
#include "warp/warp.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace bubbles;

int main(int argc, char** argv) {
    // Each transform's map from the table to the buffer, as wlroots lays the buffer out.
    struct Turn {
        const char* name;
        double m[4];
    };
    static const Turn turns[] = {{"normal", {1, 0, 0, 1}},       {"90", {0, 1, -1, 0}},
                                 {"180", {-1, 0, 0, -1}},        {"270", {0, -1, 1, 0}},
                                 {"flipped", {-1, 0, 0, 1}},     {"flipped-90", {0, 1, 1, 0}},
                                 {"flipped-180", {1, 0, 0, -1}}, {"flipped-270", {0, -1, -1, 0}}};
    bool json = false;
    const Turn* turn = &turns[0];
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--json") == 0) {
            json = true;
            continue;
        }
        if (std::strcmp(argv[i], "--transform") == 0 && i + 1 < argc) {
            ++i;
            turn = nullptr;
            for (const Turn& t : turns)
                if (std::strcmp(argv[i], t.name) == 0) turn = &t;
            if (turn) continue;
        }
        std::fprintf(stderr, "usage: render-bench [--json] [--transform normal|90|180|270|"
                             "flipped|flipped-90|flipped-180|flipped-270]\n");
        return 2;
    }
    const int W = 1920, H = 1080, cw = 800, ch = 600, bubbles = 8, frames = 60;
    Eigen::Matrix2d linear;
    linear << turn->m[0], turn->m[1], turn->m[2], turn->m[3];
    const warp::Vec2 far = linear * warp::Vec2(W, H);
    // The buffer: the table's size, turned; the table placed inside it.
    const int BW = static_cast<int>(std::abs(far.x())), BH = static_cast<int>(std::abs(far.y()));
    const warp::Affine table_to_buffer(linear, {-std::min(0.0, far.x()), -std::min(0.0, far.y())});
    std::vector<uint32_t> frame(static_cast<size_t>(BW) * BH);
    render::Image32 dst{frame.data(), BW, BH, BW, false};
    // One content image per bubble, as the compositor has one texture per client: a single
    // shared image would stay in the cache and flatter the figures.
    std::vector<std::vector<uint32_t>> contents(
        bubbles, std::vector<uint32_t>(static_cast<size_t>(cw) * ch));
    std::vector<render::Image32> sources;
    for (int b = 0; b < bubbles; ++b) {
        auto& content = contents[static_cast<size_t>(b)];
        for (int y = 0; y < ch; ++y)
            for (int x = 0; x < cw; ++x)
                content[static_cast<size_t>(y) * cw + x] =
                    0xff000000u | static_cast<uint32_t>((x * 3 + b) & 0xff) << 16 |
                    static_cast<uint32_t>((y * 5) & 0xff) << 8 |
                    static_cast<uint32_t>(((x ^ y) * 7) & 0xff);
        sources.push_back({content.data(), cw, ch, cw, std::getenv("BENCH_ALPHA") == nullptr});
    }

    const warp::Rect R = warp::Rect::from_size(cw, ch);
    warp::Warper warper;
    auto w = warper.compute(warp::demo_shape("blob", R), R, {});
    if (!w) {
        std::fprintf(stderr, "render-bench: %s\n", w.error().message.c_str());
        return 1;
    }
    std::vector<render::DrawMesh> meshes(bubbles);
    for (int b = 0; b < bubbles; ++b) {
        warp::Similarity pose;
        pose.translation = {(b % 4) * 370.0, (b / 4) * 460.0};
        meshes[static_cast<size_t>(b)].build(w->mesh, table_to_buffer.compose(pose));
    }

    render::RasterStats last;
    std::vector<double> ms;
    for (int f = 0; f < frames; ++f) {
        const auto t0 = std::chrono::steady_clock::now();
        render::fill_box(dst, {0, 0, BW, BH}, 0xff202830u);
        render::RasterStats sum;
        for (size_t b = 0; b < meshes.size(); ++b) {
            const auto s =
                render::draw_mesh(meshes[b], {&sources[b], 0, 0, 1, 1}, dst, {0, 0, BW, BH});
            sum.pixels += s.pixels;
            sum.copied_pixels += s.copied_pixels;
            sum.triangles += s.triangles;
        }
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        last = sum;
    }
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2], best = ms.front();
    if (json) {
        std::printf(
            "{\"frame\":[%d,%d],\"transform\":\"%s\",\"bubbles\":%d,\"bubble_size\":[%d,%d],"
            "\"frames\":%d,"
            "\"median_ms\":%.3f,\"best_ms\":%.3f,\"pixels\":%ld,\"copied_pixels\":%ld,"
            "\"triangles\":%d}\n",
            W, H, turn->name, bubbles, cw, ch, frames, median, best, last.pixels,
            last.copied_pixels, last.triangles);
    } else {
        std::printf(
            "full frame %dx%d (%s) with %d bubbles of %dx%d: median %.2f ms, best %.2f ms (%d "
            "frames)\n",
            W, H, turn->name, bubbles, cw, ch, median, best, frames);
        std::printf("pixels drawn %ld, of which copied %ld (%.0f%%), filtered %ld; %d triangles\n",
                    last.pixels, last.copied_pixels,
                    100.0 * last.copied_pixels / std::max(1L, last.pixels),
                    last.pixels - last.copied_pixels, last.triangles);
    }
    return 0;
}
