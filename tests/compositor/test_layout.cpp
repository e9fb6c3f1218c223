// The layout engine in the running compositor: obstacle masks loaded from PNG files through
// bubblectl push bubbles off them, pushed bubbles stop at the table's edge, grouped bubbles
// gather, pinned ones stay; a screenshot sequence shows a bubble avoiding a moving obstacle.
#include "harness.hpp"
#include "picture_checks.hpp"
#include "shipped_config.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace bubbles::test {
namespace {

struct Box {
    double x0, y0, x1, y1;
};

// A mask the size of the table at a quarter of its resolution, white on the boxes.
std::string write_mask(const std::string& name, const std::vector<Box>& boxes) {
    const int w = 480, h = 270;
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    for (const Box& b : boxes)
        cairo_rectangle(cr, b.x0 / 4, b.y0 / 4, (b.x1 - b.x0) / 4, (b.y1 - b.y0) / 4);
    cairo_fill(cr);
    cairo_destroy(cr);
    const std::string path = artefact_dir() + "/" + name + ".png";
    cairo_surface_write_to_png(surface, path.c_str());
    cairo_surface_destroy(surface);
    return path;
}

// The bubble's warping grid on the table: its vertices cover the bubble, its border is the
// outline.
std::vector<Point> mesh_points(Session& s, uint32_t id) {
    const CommandResult r = s.ctl("--json mesh " + std::to_string(id));
    const json doc = json::parse(r.out, nullptr, false);
    if (doc.is_discarded() || !doc.contains("table")) return {};
    return polygon_of(doc["table"]);
}

// How far the bubble reaches into the box (0: not at all).
double depth_in(const std::vector<Point>& points, const Box& b) {
    double worst = 0;
    for (const auto& [x, y] : points)
        if (x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1)
            worst = std::max(worst, std::min({x - b.x0, b.x1 - x, y - b.y0, b.y1 - y}));
    return worst;
}

double gap_between(const std::vector<Point>& a, const std::vector<Point>& b) {
    double best = 1e300;
    for (const auto& [ax, ay] : a)
        for (const auto& [bx, by] : b) best = std::min(best, std::hypot(ax - bx, ay - by));
    return best;
}

// The event a "nothing moved" check waits for: the compositor draws `frames` whole frames
// (`bubblectl repaint`), in which whatever was going to move would have moved; false when
// they never come.
bool frames_pass(Session& s, int frames = 30) {
    if (s.ctl("repaint " + std::to_string(frames)).status != 0) return false;
    return wait_until(
        [&] {
            const json stats = json::parse(s.ctl("--json stats").out, nullptr, false);
            return stats.is_object() && !stats["outputs"].empty() &&
                   stats["outputs"][0]["frames"].get<int>() >= frames;
        },
        20);
}

// Waits until no bubble has moved for a while; the last list.
json wait_rest(Session& s, double seconds = 10) {
    json last = s.list();
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int still = 0;
    while (std::chrono::steady_clock::now() < end && still < 3) {
        sleep_for(0.25);
        json now = s.list();
        bool same = now.size() == last.size();
        for (size_t i = 0; same && i < now.size(); ++i)
            same =
                std::abs(now[i]["pose"]["x"].get<double>() - last[i]["pose"]["x"].get<double>()) <
                    0.01 &&
                std::abs(now[i]["pose"]["y"].get<double>() - last[i]["pose"]["y"].get<double>()) <
                    0.01;
        still = same ? still + 1 : 0;
        last = std::move(now);
    }
    if (still < 3) ADD_FAILURE() << "the bubbles did not come to rest within " << seconds << " s";
    return last;
}

uint32_t start_foot(Session& s, const std::string& app) {
    if (!s.started()) {
        ADD_FAILURE() << "the compositor did not start: " << s.compositor().err();
        return 0;
    }
    s.spawn("foot --app-id=" + app + " sh -c 'echo " + app + "; exec sleep 600'");
    const auto b = s.wait_bubble(app, 30);
    return b ? (*b)["id"].get<uint32_t>() : 0;
}

// Two foot bubbles with the centres of their S moved to the two points.
std::pair<uint32_t, uint32_t> two_bubbles_at(Session& s, const std::string& app, Point first,
                                             Point second) {
    const uint32_t a = start_foot(s, app + "1"), b = start_foot(s, app + "2");
    if (!a || !b) return {0, 0};
    for (const auto& [id, at] : {std::pair(a, first), std::pair(b, second)})
        if (s.ctl("move " + std::to_string(id) + " " + std::to_string(at.first) + " " +
                  std::to_string(at.second))
                .status != 0)
            return {0, 0};
    return {a, b};
}

} // namespace

TEST(Layout, AnObstacleUnderABubblePushesItOffAndPinningHoldsIt) {
    Session s;
    const uint32_t id = start_foot(s, "layout-a");
    ASSERT_NE(id, 0u) << s.compositor().err();
    wait_rest(s);
    const std::vector<Point> before = mesh_points(s, id);
    ASSERT_FALSE(before.empty());
    // A block over the middle of the bubble.
    double cx = 0, cy = 0;
    for (const auto& [x, y] : before) cx += x, cy += y;
    cx /= double(before.size()), cy /= double(before.size());
    const Box block{cx - 120, cy - 100, cx + 120, cy + 100};
    ASSERT_GT(depth_in(before, block), 50);

    // Pinned, the bubble stays on it.
    ASSERT_EQ(s.ctl("pin " + std::to_string(id) + " on").status, 0);
    const CommandResult loaded = s.ctl("obstacles load " + write_mask("layout-block", {block}));
    ASSERT_EQ(loaded.status, 0) << loaded.err;
    EXPECT_NE(loaded.out.find("480x270"), std::string::npos) << loaded.out;
    ASSERT_TRUE(frames_pass(s));
    wait_rest(s);
    EXPECT_TRUE(list_entry(s.list(), id)["pinned"].get<bool>());
    EXPECT_GT(depth_in(mesh_points(s, id), block), 50);

    // Let go, it is off the block within a few seconds and stays off.
    ASSERT_EQ(s.ctl("pin " + std::to_string(id) + " off").status, 0);
    wait_rest(s);
    const std::vector<Point> after = mesh_points(s, id);
    EXPECT_LE(depth_in(after, block), 1.0);
    for (const auto& [x, y] : after) {
        EXPECT_GE(x, -1);
        EXPECT_LE(x, 1921);
    }
    EXPECT_TRUE(drawn_where_listed(s, "layout-off-the-block", id));

    // Cleared, nothing moves it back.
    const json placed = list_entry(s.list(), id)["pose"];
    ASSERT_EQ(s.ctl("obstacles clear").status, 0);
    const json rest = wait_rest(s);
    EXPECT_EQ(list_entry(rest, id)["pose"], placed);
    // At rest the simulation sleeps: no steps, no timer.
    const auto steps = [&] {
        const json stats = json::parse(s.ctl("--json stats").out, nullptr, false);
        return stats.is_discarded() ? json() : stats["layout"];
    };
    const json before_sleep = steps();
    ASSERT_TRUE(before_sleep.is_object());
    EXPECT_FALSE(before_sleep["running"].get<bool>());
    EXPECT_GT(before_sleep["steps"].get<uint64_t>(), 0u);
    ASSERT_TRUE(frames_pass(s, 60)) << "the compositor drew on meanwhile";
    EXPECT_EQ(steps()["steps"], before_sleep["steps"]);
}

TEST(Layout, APushedBubbleStopsAtTheTableEdge) {
    Session s;
    const uint32_t id = start_foot(s, "layout-push");
    ASSERT_NE(id, 0u) << s.compositor().err();
    wait_rest(s);
    const double x0 = list_entry(s.list(), id)["pose"]["x"].get<double>();
    ASSERT_EQ(s.ctl("push " + std::to_string(id) + " 100000 0").status, 0);
    const json rest = wait_rest(s);
    EXPECT_GT(list_entry(rest, id)["pose"]["x"].get<double>(), x0 + 100);
    const auto points = mesh_points(s, id);
    ASSERT_FALSE(points.empty());
    double right = 0;
    for (const auto& [x, y] : points) right = std::max(right, x);
    EXPECT_LE(right, 1921);
    EXPECT_GT(right, 1900); // it went all the way
    EXPECT_TRUE(drawn_where_listed(s, "layout-pushed", id));
}

TEST(Layout, GroupedBubblesGatherWithinTheirBondLength) {
    Session s("bond-length 40\n");
    const auto [a, b] = two_bubbles_at(s, "layout-g", {300, 300}, {1600, 800});
    ASSERT_NE(a, 0u) << s.compositor().err();
    ASSERT_EQ(s.ctl("scale " + std::to_string(a) + " 0.5").status, 0);
    ASSERT_EQ(s.ctl("scale " + std::to_string(b) + " 0.5").status, 0);
    wait_rest(s);
    ASSERT_GT(gap_between(mesh_points(s, a), mesh_points(s, b)), 500);

    // Bad groups change nothing.
    EXPECT_EQ(s.ctl("group " + std::to_string(a)).status, 1);
    EXPECT_EQ(s.ctl("group " + std::to_string(a) + " 999").status, 1);
    EXPECT_EQ(s.ctl("group " + std::to_string(a) + " " + std::to_string(a)).status, 1);
    EXPECT_EQ(s.ctl("ungroup " + std::to_string(a)).status, 1);

    const CommandResult grouped = s.ctl("group " + std::to_string(a) + " " + std::to_string(b));
    ASSERT_EQ(grouped.status, 0) << grouped.err;
    const json rest = wait_rest(s, 20);
    EXPECT_EQ(list_entry(rest, a)["group"], json::array({b}));
    const double gap = gap_between(mesh_points(s, a), mesh_points(s, b));
    EXPECT_LE(gap, 40 + 2);
    EXPECT_GT(gap, 0);
    EXPECT_TRUE(drawn_where_listed(s, "layout-grouped", a));
    EXPECT_TRUE(drawn_where_listed(s, "layout-grouped", b));
    ASSERT_EQ(s.ctl("ungroup " + std::to_string(b)).status, 0);
    EXPECT_TRUE(list_entry(s.list(), a)["group"].empty());
}

TEST(Layout, ABubbleAvoidsAnObstacleThatMoves) {
    Session s;
    const uint32_t id = start_foot(s, "layout-avoid");
    ASSERT_NE(id, 0u) << s.compositor().err();
    wait_rest(s);
    // A hand's shadow sweeping in from the left, across the bubble.
    for (int k = 0; k < 6; ++k) {
        const double x = 150.0 * k;
        const Box shadow{x, 250, x + 300, 830};
        const std::string name = "layout-avoid-" + std::to_string(k);
        const CommandResult r = s.ctl("obstacles load " + write_mask(name + "-mask", {shadow}));
        ASSERT_EQ(r.status, 0) << r.err;
        wait_rest(s);
        EXPECT_LE(depth_in(mesh_points(s, id), shadow), 1.0) << "step " << k;
        // The picture, with the shadow drawn in where it lies.
        if (!s.settled_screenshot(name)) continue;
        const std::string path = artefact_dir() + "/" + name + ".png";
        cairo_surface_t* shot = cairo_image_surface_create_from_png(path.c_str());
        cairo_t* cr = cairo_create(shot);
        cairo_set_source_rgba(cr, 0.8, 0.2, 0.2, 0.45);
        cairo_rectangle(cr, shadow.x0, shadow.y0, shadow.x1 - shadow.x0, shadow.y1 - shadow.y0);
        cairo_fill(cr);
        cairo_destroy(cr);
        cairo_surface_write_to_png(shot, path.c_str());
        cairo_surface_destroy(shot);
        std::filesystem::remove(artefact_dir() + "/" + name + "-mask.png");
    }
}

TEST(Layout, AutoFitShrinksABubbleWithNoRoomAndGrowsItBack) {
    // Free surface only in the top-left corner, smaller than the bubble.
    const Box blocked_right{560, 0, 1920, 1080}, blocked_below{0, 380, 560, 1080};
    const std::string mask = write_mask("layout-corner", {blocked_right, blocked_below});
    for (const bool fit : {false, true}) {
        SCOPED_TRACE(fit ? "auto-fit on" : "auto-fit off");
        Session s(fit ? "auto-fit on\n" : "");
        const uint32_t id = start_foot(s, fit ? "layout-fit" : "layout-nofit");
        ASSERT_NE(id, 0u) << s.compositor().err();
        wait_rest(s);
        ASSERT_EQ(s.ctl("obstacles load " + mask).status, 0);
        const json rest = wait_rest(s, 15);
        const double scale = list_entry(rest, id)["pose"]["scale"].get<double>();
        const auto points = mesh_points(s, id);
        const double depth =
            std::max(depth_in(points, blocked_right), depth_in(points, blocked_below));
        if (!fit) {
            // No room anywhere: it stays as big as it is, where it is.
            EXPECT_DOUBLE_EQ(scale, 1.0);
            EXPECT_GT(depth, 1.0);
            continue;
        }
        EXPECT_LT(scale, 1.0);
        EXPECT_GT(scale, 0.5);
        EXPECT_LE(depth, 1.0);
        EXPECT_TRUE(drawn_where_listed(s, "layout-auto-fit", id));
        // The obstacles gone, it has its size back.
        ASSERT_EQ(s.ctl("obstacles clear").status, 0);
        EXPECT_NEAR(list_entry(wait_rest(s), id)["pose"]["scale"].get<double>(), 1.0, 1e-9);
    }
}

TEST(Layout, SuperAndTheLeftButtonDragABubbleThatOthersGiveWayTo) {
    Session s;
    const auto [a, b] = two_bubbles_at(s, "layout-drag", {500, 540}, {1400, 540});
    ASSERT_NE(a, 0u) << s.compositor().err();
    const json before = wait_rest(s);
    const double ax = list_entry(before, a)["pose"]["x"].get<double>();
    const double bx = list_entry(before, b)["pose"]["x"].get<double>();
    // Super held while the pointer drags bubble a 500 px to the right, into bubble b's place.
    HeldModifier super(s, "logo");
    ASSERT_TRUE(super.held()) << s.stats().dump();
    std::ostringstream steps;
    steps << "move 500 540 press 272";
    for (int k = 1; k <= 25; ++k) steps << " move " << 500 + 20 * k << " 540";
    steps << " release 272";
    const CommandResult dragged = s.pointer(steps.str());
    ASSERT_EQ(dragged.status, 0) << dragged.err;
    EXPECT_TRUE(super.let_go());
    const json after = wait_rest(s);
    // The dragged bubble went where the pointer took it, most of 500 px (the two part once
    // it is let go), and the other made way.
    EXPECT_GT(list_entry(after, a)["pose"]["x"].get<double>(), ax + 300);
    EXPECT_GT(std::abs(list_entry(after, b)["pose"]["x"].get<double>() - bx) +
                  std::abs(list_entry(after, b)["pose"]["y"].get<double>() -
                           list_entry(before, b)["pose"]["y"].get<double>()),
              20);
    // At rest they do not overlap: no point of one is more than a pixel inside the other.
    const auto outline_b = polygon_of(list_entry(after, b)["outline"]);
    int inside = 0;
    for (const auto& [x, y] : mesh_points(s, a))
        if (polygon_contains(outline_b, x, y) && distance_to_polygon(outline_b, x, y) > 1) ++inside;
    EXPECT_EQ(inside, 0);
}

TEST(Layout, BadInputChangesNothing) {
    Session s;
    const uint32_t id = start_foot(s, "layout-bad");
    ASSERT_NE(id, 0u);
    const std::string sid = std::to_string(id);
    const json before = list_entry(wait_rest(s), id);
    const CommandResult missing = s.ctl("obstacles load /nonexistent/mask.png");
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("no such file"), std::string::npos) << missing.err;
    const std::string not_png = artefact_dir() + "/layout-not-an-image.png";
    { std::ofstream(not_png) << "not an image"; }
    EXPECT_EQ(s.ctl("obstacles load " + not_png).status, 1);
    EXPECT_EQ(s.ctl("obstacles shake").status, 1);
    EXPECT_EQ(s.ctl("pin " + sid + " maybe").status, 1);
    EXPECT_EQ(s.ctl("push " + sid + " nan 0").status, 1); // refused by bubblectl itself
    EXPECT_EQ(s.ctl("push 999 10 0").status, 1);
    EXPECT_EQ(s.ctl("pin 999 on").status, 1);
    ASSERT_TRUE(frames_pass(s));
    const json after = list_entry(s.list(), id);
    EXPECT_EQ(after["pose"], before["pose"]);
    EXPECT_FALSE(after["pinned"].get<bool>());
}

TEST(Layout, WithTheEngineOffBubblesStayWhereTheyArePut) {
    Session s("layout off\n");
    // Right on top of each other.
    const auto [a, b] = two_bubbles_at(s, "layout-off", {1000, 560}, {960, 540});
    ASSERT_NE(a, 0u) << s.compositor().err();
    const json list = s.list();
    EXPECT_EQ(s.ctl("push " + std::to_string(a) + " 100 0").status, 1);
    ASSERT_TRUE(frames_pass(s));
    const json later = s.list();
    EXPECT_EQ(list_entry(later, a)["pose"], list_entry(list, a)["pose"]);
    EXPECT_EQ(list_entry(later, b)["pose"], list_entry(list, b)["pose"]);
}

} // namespace bubbles::test

namespace bubbles::test {
namespace {

// The scene a simulated camera sees: a table of 640x360 camera pixels (the 1920x1080 table
// at a third), free, with a dark object appearing over the box (table coordinates) at
// `appears` seconds after the camera opens.
void write_scene(const std::string& path, const Box& box, double appears,
                 const std::string& projector) {
    std::ofstream(path) << "{\"table\": [640, 360], \"stripes\": {\"period\": 8},"
                        << " \"projector\": \"" << projector << "\","
                        << " \"objects\": [{\"name\": \"cup\", \"albedo\": 0.06, \"box\": ["
                        << box.x0 / 3 << ", " << box.y0 / 3 << ", " << (box.x1 - box.x0) / 3 << ", "
                        << (box.y1 - box.y0) / 3 << "], \"appears\": " << appears << "}]}\n";
}

json sensing_status(Session& s) {
    const json doc = json::parse(s.ctl("--json sensing status").out, nullptr, false);
    return doc.is_discarded() ? json::object() : doc;
}

} // namespace

// A cup appears under a bubble's edge in the simulated camera's view; the time from the camera
// seeing it to the bubble being off it. config: more configuration; projector: the scene's
// "projector" (own stripes, or the compositor's pattern frames).
// then: what the caller checks in the same session, before the last screenshot is taken.
void cup_appears_under_a_bubble(const std::string& config, const std::string& projector,
                                const std::string& name,
                                const std::function<void(Session&, uint32_t)>& then = {}) {
    // The camera's scene is written once the bubble is placed; until then the camera is
    // missing, which the sensing thread reports and retries.
    const std::string scene =
        artefact_dir() + "/sensing-scene-" + std::to_string(getpid()) + ".json";
    std::filesystem::remove(scene);
    Session s("sensing-camera sim:" + scene + "\n" + config);
    const uint32_t id = start_foot(s, "sensed");
    ASSERT_NE(id, 0u) << s.compositor().err();
    wait_rest(s);
    const std::vector<Point> before = mesh_points(s, id);
    ASSERT_FALSE(before.empty());
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const auto& [x, y] : before)
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    // A cup under the bubble, near its right edge.
    const double cy = (y0 + y1) / 2;
    const Box cup{x1 - 150, cy - 45, x1 - 60, cy + 45};
    ASSERT_GT(depth_in(before, cup), 25);
    const json missing = sensing_status(s);
    EXPECT_TRUE(missing.value("enabled", false));
    EXPECT_FALSE(missing.value("running", true));

    write_scene(scene, cup, 1.0, projector);
    // Until the camera has seen the cup.
    bool seen = false;
    for (int i = 0; i < 400 && !seen; ++i) {
        const json st = sensing_status(s);
        seen = st.value("running", false) && st.value("last_frame_time", -1.0) >= 1.04;
        if (!seen) sleep_for(0.02);
    }
    ASSERT_TRUE(seen) << sensing_status(s).dump() << s.compositor().err();
    const auto t0 = std::chrono::steady_clock::now();
    double depth = depth_in(mesh_points(s, id), cup), elapsed = 0;
    while (depth > 1 && elapsed < 10) {
        sleep_for(0.03);
        depth = depth_in(mesh_points(s, id), cup);
        elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    std::printf("off the cup %.2f s after the camera saw it\n", elapsed);
    EXPECT_LE(depth, 1.0);
    // A generous bound on the event (how fast is the layout benchmark's figure).
    EXPECT_LE(elapsed, 5.0);

    const json st = sensing_status(s);
    EXPECT_GT(st.value("fps", 0.0), 0.0) << st.dump(); // frames flow
    EXPECT_LT(st.value("last_mask_age", 9.0), 5.0) << st.dump();
    EXPECT_GE(st.value("masks_applied", 0), 1);
    if (projector == "compositor") {
        EXPECT_GT(st.value("pattern_frames", 0), 10) << st.dump();
    }
    // Reported (how fast it is, make bench-sensing measures).
    EXPECT_GT(st.value("last_latency_ms", 0.0), 0.0) << st.dump();
    // The missing camera was reported once, then its return.
    const std::string err = s.compositor().err();
    size_t reports = 0;
    for (size_t at = err.find("sensing:"); at != std::string::npos;
         at = err.find("sensing:", at + 1))
        ++reports;
    EXPECT_EQ(reports, 2u) << err;
    if (then) then(s, id);
    s.screenshot(name);
    std::filesystem::remove(scene);
}

TEST(Sensing, AnObstacleTheCameraSeesAppearUnderABubbleMovesItOff) {
    cup_appears_under_a_bubble("", "own", "sensing-off-the-cup");
}

// The camera sees only what the compositor projects: its pattern frames, read back from the
// output, are the only light on the simulated table.
TEST(Sensing, WithTheCompositorsOwnPatternFramesTheBubbleKeepsOffTheCupToo) {
    cup_appears_under_a_bubble("sensing-pattern interleaved\nsensing-pattern-rate 30\n"
                               "sensing-pattern-period 24\n",
                               "compositor", "sensing-pattern-frames");
}

} // namespace bubbles::test

namespace bubbles::test {

// While the table is scanned the output shows the stripes alone, in every frame.
TEST(Sensing, InScanModeTheOutputShowsTheStripesAndTheCameraSeesThem) {
    // Along every row: bright and dark every 12 pixels, the period 24 of a cosine, and
    // nothing else.
    const auto stripes_alone = [](const Image& shot, const std::string& what) {
        for (int y : {60, 300, 540, 780, 1020}) {
            int crossings = 0;
            for (int x = 1; x < shot.width; ++x) {
                const bool a = (shot.at(x - 1, y) & 0xff) > 128;
                const bool b = (shot.at(x, y) & 0xff) > 128;
                if (a != b) ++crossings;
            }
            EXPECT_NEAR(crossings, 2 * shot.width / 24, 2)
                << what << ", row " << y << ": not the stripes of period 24 alone";
        }
    };
    cup_appears_under_a_bubble(
        "sensing-pattern scan\nsensing-pattern-rate 30\nsensing-pattern-period 24\n", "compositor",
        "sensing-scan-mode", [&](Session& s, uint32_t id) {
            // A bubble moved while the table is scanned is not drawn over the stripes.
            for (int k = 0; k < 4; ++k) {
                const std::string to = std::to_string(860 + 60 * k) + " 540";
                ASSERT_EQ(s.ctl("move " + std::to_string(id) + " " + to).status, 0);
                const auto shot = s.screenshot("sensing-scan-moved-" + std::to_string(k));
                ASSERT_TRUE(shot);
                stripes_alone(*shot, "moved to " + to);
            }
        });
    const auto shot = Image::load_png(artefact_dir() + "/sensing-scan-mode.png");
    ASSERT_TRUE(shot);
    stripes_alone(*shot, "at rest");
}

// bubblectl sensing calibrate: the compositor shows the Gray-code patterns, the simulated
// camera (tilted, blurred, noisy) takes them, and the homography found is the true one.
TEST(Sensing, TheCompositorCalibratesTheCameraByShowingThePatterns) {
    const std::string scene = std::string(BUBBLES_SCENES) + "/table-camera.json";
    const std::string file =
        artefact_dir() + "/table-calibration-" + std::to_string(getpid()) + ".json";
    std::filesystem::remove(file);
    Session s("sensing-camera sim:" + scene + "\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    for (int i = 0; i < 100 && !sensing_status(s).value("running", false); ++i) sleep_for(0.05);
    const CommandResult started = s.ctl("sensing calibrate " + file);
    ASSERT_EQ(started.status, 0) << started.err;
    EXPECT_EQ(s.ctl("sensing calibrate " + file).status, 1) << "a second one while running";
    json st;
    for (int i = 0; i < 300; ++i) {
        st = sensing_status(s);
        if (st.value("calibrated", false) ||
            st.value("calibration", std::string()).rfind("failed", 0) == 0)
            break;
        sleep_for(0.1);
    }
    ASSERT_TRUE(st.value("calibrated", false)) << st.dump() << s.compositor().err();
    EXPECT_EQ(st.value("calibration", std::string()), "done");
    std::ifstream in(file);
    const json c = json::parse(in, nullptr, false);
    ASSERT_FALSE(c.is_discarded());
    EXPECT_EQ(c["table"], json::array({640, 360}));
    // Against the scene's table→camera homography: camera points mapped to the table.
    const double H[3][3] = {{0.9, 0.05, 30}, {-0.03, 1.1, 40}, {0.00006, 0.00009, 1}};
    double worst = 0;
    for (double ty = 40; ty < 330; ty += 40)
        for (double tx = 40; tx < 610; tx += 50) {
            const double w = H[2][0] * tx + H[2][1] * ty + H[2][2];
            const double cx = (H[0][0] * tx + H[0][1] * ty + H[0][2]) / w;
            const double cy = (H[1][0] * tx + H[1][1] * ty + H[1][2]) / w;
            const auto& m = c["camera_to_table"];
            const double v =
                m[2][0].get<double>() * cx + m[2][1].get<double>() * cy + m[2][2].get<double>();
            const double fx =
                (m[0][0].get<double>() * cx + m[0][1].get<double>() * cy + m[0][2].get<double>()) /
                v;
            const double fy =
                (m[1][0].get<double>() * cx + m[1][1].get<double>() * cy + m[1][2].get<double>()) /
                v;
            worst = std::max(worst, std::hypot(fx - tx, fy - ty));
        }
    std::printf("calibrated by the compositor: worst error %.3f table px\n", worst);
    EXPECT_LE(worst, 0.5);
    // It goes on scanning, now through the calibration.
    const uint64_t frames = st.value("frames", 0);
    EXPECT_TRUE(wait_until([&] { return sensing_status(s).value("frames", 0u) > frames; }, 10))
        << sensing_status(s).dump();
    std::filesystem::remove(file);
    std::filesystem::remove(file + ".map");
}

// A camera that is a short image sequence: it plays once, its end is reported once, and the
// compositor draws on and answers meanwhile.
TEST(Sensing, ACameraThatEndsIsReportedOnceAndTheCompositorKeepsDrawing) {
    const std::string dir = artefact_dir() + "/sensing-short-" + std::to_string(getpid());
    std::filesystem::create_directories(dir);
    for (int i = 0; i < 3; ++i) {
        cairo_surface_t* frame = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 320, 180);
        cairo_t* cr = cairo_create(frame);
        cairo_set_source_rgb(cr, 0.2 + 0.2 * i, 0.2 + 0.2 * i, 0.2 + 0.2 * i);
        cairo_paint(cr);
        cairo_destroy(cr);
        cairo_surface_write_to_png(frame, (dir + "/frame_0" + std::to_string(i) + ".png").c_str());
        cairo_surface_destroy(frame);
    }
    Session s("layout off\nsensing-camera " + dir + "/frame_%02d.png\n");
    const uint32_t id = start_foot(s, "watched");
    ASSERT_NE(id, 0u) << s.compositor().err();
    ASSERT_TRUE(
        wait_until([&] { return s.compositor().err().find("has ended") != std::string::npos; }, 20))
        << "the end was never reported: " << s.compositor().err();
    // The sensing thread says it is done with the file: it will not be played again.
    ASSERT_TRUE(wait_until([&] { return sensing_status(s).value("ended", false); }, 10))
        << sensing_status(s).dump();
    const std::string err = s.compositor().err();
    const auto count = [&](const std::string& what) {
        size_t n = 0;
        for (size_t at = err.find(what); at != std::string::npos; at = err.find(what, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count("has ended"), 1u) << err;
    EXPECT_EQ(count("gives frames again"), 0u) << err;
    EXPECT_EQ(sensing_status(s).value("frames", 0), 3) << "not played exactly once";
    EXPECT_EQ(s.ctl("move " + std::to_string(id) + " 700 500").status, 0);
    EXPECT_TRUE(s.screenshot("sensing-camera-ended"));
    EXPECT_TRUE(s.compositor().alive());
    std::filesystem::remove_all(dir);
}

TEST(Sensing, ABadCalibrationKeepsSensingOffAndSaysWhy) {
    const std::string bad =
        artefact_dir() + "/bad-calibration-" + std::to_string(getpid()) + ".json";
    std::ofstream(bad) << "{\"camera\": [640, 480]}\n";
    Session s("sensing-camera sim:/nonexistent.json\nsensing-calibration " + bad + "\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const uint32_t id = start_foot(s, "uncalibrated");
    EXPECT_NE(id, 0u);
    const json st = sensing_status(s);
    EXPECT_FALSE(st.value("enabled", true)) << st.dump();
    EXPECT_NE(st.value("problem", std::string()).find("not a calibration"), std::string::npos)
        << st.dump();
    EXPECT_NE(s.compositor().err().find("sensing stays off"), std::string::npos);
    std::filesystem::remove(bad);
}

} // namespace bubbles::test
