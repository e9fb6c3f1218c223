// The operations of paper 6.1 and 6.2 through bubblectl, checked through the list, the
// mapping and screenshots; bad input gives an error and changes nothing.
#include "harness.hpp"
#include "picture_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <sstream>

namespace bubbles::test {
namespace {

// A bubble, its id, and its list entry: of a foot with text, or of the coordinate client.
struct Fixture {
    Session s;
    uint32_t id = 0;
    json before;
    explicit Fixture(const char* app = "ops", bool coordinates = false) {
        s.spawn(coordinates ? coordinate_app(app)
                            : std::string("foot --app-id=") + app +
                                  " sh -c 'i=0; while [ $i -lt 60 ]; do i=$((i+1)); echo line $i "
                                  "of an operated bubble; done; exec sleep 600'");
        if (auto b = s.wait_bubble(app, 30)) {
            before = *b;
            id = (*b)["id"].get<uint32_t>();
        }
    }
    std::string sid() const { return std::to_string(id); }
};

TEST(Operations, AFreeformEditMovesTheOutlineAsEquation5Says) {
    Fixture f("ops", true);
    ASSERT_NE(f.id, 0u) << f.s.compositor().err();
    // Drag the top of S upwards by 60 px: the shape point under L0 follows the drag, points
    // far from it stay (equation 5, σ = |Lt − L0|).
    const auto& shape = f.before["shape"];
    size_t top = 0;
    for (size_t k = 0; k < shape.size(); ++k)
        if (shape[k][1].get<double>() < shape[top][1].get<double>()) top = k;
    const Point L0 =
        pose_apply(f.before["pose"], shape[top][0].get<double>(), shape[top][1].get<double>());
    std::ostringstream args;
    args << "edit " << f.id << " " << L0.first << " " << L0.second << " " << L0.first << " "
         << L0.second - 60;
    const CommandResult r = f.s.ctl(args.str());
    ASSERT_EQ(r.status, 0) << r.err;
    const json after = list_entry(f.s.list(), f.id);
    double top_after = 1e9, bottom_before = -1e9, bottom_after = -1e9;
    for (const auto& p : after["shape"]) top_after = std::min(top_after, p[1].get<double>());
    for (const auto& p : shape) bottom_before = std::max(bottom_before, p[1].get<double>());
    for (const auto& p : after["shape"]) bottom_after = std::max(bottom_after, p[1].get<double>());
    EXPECT_NEAR(top_after, shape[top][1].get<double>() - 60, 3.0)
        << "the dragged point follows the drag";
    EXPECT_NEAR(bottom_after, bottom_before, 1.0) << "the far side stays";
    EXPECT_NE(after["outline"], f.before["outline"]);
    EXPECT_TRUE(shows_content_as_mapped(f.s, "op-edit", f.id));
    // A drag that would fold S onto itself, or out of R, is refused and changes nothing.
    std::ostringstream fold;
    fold << "edit " << f.id << " " << L0.first << " " << L0.second << " " << L0.first << " "
         << L0.second + 2000;
    const CommandResult refused = f.s.ctl(fold.str());
    EXPECT_EQ(refused.status, 1);
    EXPECT_NE(refused.err.find("refused"), std::string::npos) << refused.err;
    EXPECT_EQ(list_entry(f.s.list(), f.id)["shape"], after["shape"]);
}

TEST(Operations, AShapeFileReplacesSAndBadShapesChangeNothing) {
    Fixture f;
    ASSERT_NE(f.id, 0u) << f.s.compositor().err();
    const double w = f.before["content"]["width"].get<double>(),
                 h = f.before["content"]["height"].get<double>();
    const std::string file = f.s.runtime_dir + "/shape.json";
    std::ofstream(file) << "[[" << w * 0.3 << "," << h * 0.3 << "],[" << w * 0.7 << "," << h * 0.3
                        << "],[" << w * 0.7 << "," << h * 0.7 << "],[" << w * 0.3 << "," << h * 0.7
                        << "]]";
    ASSERT_EQ(f.s.ctl("shape " + f.sid() + " " + file).status, 0);
    const json after = list_entry(f.s.list(), f.id);
    ASSERT_EQ(after["shape"].size(), 4u);
    const auto bad = [&](const std::string& name, const std::string& text) {
        const std::string path = f.s.runtime_dir + "/" + name + ".json";
        std::ofstream(path) << text;
        const CommandResult r = f.s.ctl("shape " + f.sid() + " " + path);
        EXPECT_NE(r.status, 0) << name;
        EXPECT_FALSE(r.err.empty()) << name;
        EXPECT_EQ(list_entry(f.s.list(), f.id)["shape"], after["shape"])
            << name << " changed the shape";
    };
    bad("bow-tie", "[[100,100],[300,300],[300,100],[100,300]]");
    bad("two-points", "[[100,100],[300,300]]");
    bad("outside", "[[-100,-100],[300,-100],[300,300]]");
    bad("not-points", "{\"points\": [1, 2, 3]}");
    // A curve of a million points is refused before anything is computed.
    {
        std::ofstream big(f.s.runtime_dir + "/million.json");
        big << "[";
        for (int k = 0; k < 1000000; ++k)
            big << (k ? "," : "") << "[" << 100 + (k % 100) << "," << 100 + k / 10000 << "]";
        big << "]";
    }
    const CommandResult r = f.s.ctl("shape " + f.sid() + " " + f.s.runtime_dir + "/million.json");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("at most"), std::string::npos) << r.err;
    EXPECT_EQ(list_entry(f.s.list(), f.id)["shape"], after["shape"]);
    EXPECT_TRUE(f.s.compositor().alive());
}

TEST(Operations, PotentialVariationAndModeChangeTheWarp) {
    Fixture f("ops", true);
    ASSERT_NE(f.id, 0u) << f.s.compositor().err();
    const double area_before =
        f.before["bounds"]["width"].get<double>() * f.before["bounds"]["height"].get<double>();
    ASSERT_EQ(f.s.ctl("vdelta " + f.sid() + " 5").status, 0);
    const json wide = list_entry(f.s.list(), f.id);
    EXPECT_DOUBLE_EQ(wide["vdelta"].get<double>(), 5.0);
    EXPECT_TRUE(shows_content_as_mapped(f.s, "op-vdelta", f.id));
    EXPECT_GT(wide["bounds"]["width"].get<double>() * wide["bounds"]["height"].get<double>(),
              area_before * 1.05)
        << "a larger V_delta gives back more of the rectangle";
    for (const char* v : {"0", "-1", "1e9", "nan", "inf"}) {
        EXPECT_NE(f.s.ctl("vdelta " + f.sid() + " " + v).status, 0) << v;
        EXPECT_EQ(list_entry(f.s.list(), f.id)["vdelta"], wide["vdelta"]) << v;
    }
    ASSERT_EQ(f.s.ctl("mode " + f.sid() + " distance").status, 0);
    ASSERT_EQ(f.s.ctl("ddelta " + f.sid() + " 120").status, 0);
    const json distance = list_entry(f.s.list(), f.id);
    EXPECT_EQ(distance["mode"], "distance");
    EXPECT_DOUBLE_EQ(distance["ddelta"].get<double>(), 120.0);
    EXPECT_NE(distance["outline"], wide["outline"]);
    EXPECT_TRUE(shows_content_as_mapped(f.s, "op-distance-mode", f.id));
    EXPECT_EQ(f.s.ctl("mode " + f.sid() + " sideways").status, 1);
    EXPECT_EQ(f.s.ctl("ddelta " + f.sid() + " 0").status, 1);
    EXPECT_EQ(list_entry(f.s.list(), f.id)["mode"], "distance");
}

TEST(Operations, MoveRotateAndScaleThePoseAndInputFollows) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& demo = s.spawn(coordinate_app("turned"));
    const auto b = s.wait_bubble("turned", 30);
    ASSERT_TRUE(b);
    const uint32_t id = (*b)["id"].get<uint32_t>();
    const std::string sid = std::to_string(id);
    ASSERT_EQ(s.ctl("move " + sid + " 900 500").status, 0);
    EXPECT_TRUE(shows_content_as_mapped(s, "op-moved", id));
    Point c = centroid_table(list_entry(s.list(), id));
    EXPECT_NEAR(c.first, 900, 0.5);
    EXPECT_NEAR(c.second, 500, 0.5);
    ASSERT_EQ(s.ctl("rotate " + sid + " 30").status, 0);
    ASSERT_EQ(s.ctl("scale " + sid + " 1.5").status, 0);
    const json turned = list_entry(s.list(), id);
    EXPECT_NEAR(turned["pose"]["rotation"].get<double>(), 30 * 3.14159265358979 / 180, 1e-9);
    EXPECT_NEAR(turned["pose"]["scale"].get<double>(), 1.5, 1e-9);
    c = centroid_table(turned);
    EXPECT_NEAR(c.first, 900, 0.5) << "rotation and scale turn around the centre of S";
    EXPECT_NEAR(c.second, 500, 0.5);
    EXPECT_EQ(s.ctl("scale " + sid + " 100").status, 1);
    EXPECT_EQ(s.ctl("rotate " + sid + " inf").status, 1);
    // The pointer follows the pose: a point near the centre reaches the point map predicts.
    const auto predicted = s.map(id, 920, 515);
    ASSERT_TRUE(predicted && predicted->is_object());
    ASSERT_EQ(s.pointer("move 921 515 move 920 515").status, 0);
    const auto got =
        eventdemo_motion(demo, (*predicted)["x"].get<double>(), (*predicted)["y"].get<double>());
    ASSERT_TRUE(got) << "no motion reached the client";
    EXPECT_NEAR(got->first, (*predicted)["x"].get<double>(), 0.02);
    EXPECT_NEAR(got->second, (*predicted)["y"].get<double>(), 0.02);
    EXPECT_TRUE(shows_content_as_mapped(s, "op-rotate-scale", id))
        << "the content shows turned and scaled as the pose says";
    ASSERT_EQ(s.ctl("rotate " + sid + " -75").status, 0);
    ASSERT_EQ(s.ctl("scale " + sid + " 0.7").status, 0);
    EXPECT_TRUE(shows_content_as_mapped(s, "op-rotate-scale-back", id));
}

TEST(Operations, FocusChangeSlidesTheContentUnderS) {
    Fixture f("ops", true);
    ASSERT_NE(f.id, 0u) << f.s.compositor().err();
    const Point c = centroid_table(f.before);
    const auto before = f.s.map(f.id, c.first, c.second);
    ASSERT_EQ(f.s.ctl("focus " + f.sid() + " 30 40").status, 0);
    const auto after = f.s.map(f.id, c.first, c.second);
    ASSERT_TRUE(before && after && before->is_object() && after->is_object());
    const double moved = std::hypot((*after)["x"].get<double>() - (*before)["x"].get<double>(),
                                    (*after)["y"].get<double>() - (*before)["y"].get<double>());
    EXPECT_NEAR(moved, 50, 1.0) << "the content under the same table point moved by the offset";
    // And what shows there is that content: the painter slid it too.
    EXPECT_TRUE(shows_content_as_mapped(f.s, "op-focus-change", f.id));
}

TEST(Operations, RectangleAlignmentMovesTheContentUnderAFixedS) {
    Fixture f("ops", true);
    EXPECT_TRUE(shows_content_as_mapped(f.s, "op-align-before", f.id));
    ASSERT_NE(f.id, 0u) << f.s.compositor().err();
    ASSERT_EQ(f.s.ctl("align " + f.sid() + " --dx 60 --zoom 1.2 --angle 10").status, 0);
    const json after = list_entry(f.s.list(), f.id);
    // S keeps its place on the table while the content moves, zooms and turns under it: its
    // points in content coordinates change, on the table they stay.
    EXPECT_NE(after["shape"], f.before["shape"]);
    ASSERT_EQ(after["shape_table"].size(), f.before["shape_table"].size());
    double worst = 0;
    for (size_t k = 0; k < after["shape_table"].size(); ++k)
        worst = std::max(worst, std::hypot(after["shape_table"][k][0].get<double>() -
                                               f.before["shape_table"][k][0].get<double>(),
                                           after["shape_table"][k][1].get<double>() -
                                               f.before["shape_table"][k][1].get<double>()));
    EXPECT_LT(worst, 0.5) << "S moved on the table";
    EXPECT_NE(after["outline"], f.before["outline"]);
    EXPECT_TRUE(shows_content_as_mapped(f.s, "op-align", f.id));
    EXPECT_EQ(f.s.ctl("align " + f.sid() + " --zoom 0").status, 1);
    EXPECT_EQ(f.s.ctl("align " + f.sid() + " --spin 3").status, 1);
    EXPECT_EQ(list_entry(f.s.list(), f.id)["shape"], after["shape"]);
}

TEST(Operations, RaiseAndLowerChangeTheStackingOrder) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn("foot --app-id=first sh -c 'exec sleep 600'");
    ASSERT_TRUE(s.wait_bubble("first"));
    s.spawn("foot --app-id=second sh -c 'exec sleep 600'");
    ASSERT_TRUE(s.wait_bubble("second"));
    const auto order = [&] {
        std::string o;
        for (const auto& b : s.list()) o += b["app_id"].get<std::string>() + " ";
        return o;
    };
    EXPECT_EQ(order(), "first second ");
    const uint32_t second = s.list()[1]["id"].get<uint32_t>();
    ASSERT_EQ(s.ctl("lower " + std::to_string(second)).status, 0);
    EXPECT_EQ(order(), "second first ");
    ASSERT_EQ(s.ctl("raise " + std::to_string(second)).status, 0);
    EXPECT_EQ(order(), "first second ");
}

TEST(Operations, ACloneShowsTheSamePixelsAndTakesInputForTheSameClient) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& demo = s.spawn(coordinate_app("original"));
    const auto original = s.wait_bubble("original", 30);
    ASSERT_TRUE(original);
    const uint32_t id = (*original)["id"].get<uint32_t>();
    ASSERT_EQ(s.ctl("move " + std::to_string(id) + " 500 400").status, 0);
    const CommandResult made = s.ctl("--json clone " + std::to_string(id) + " 1300 650");
    ASSERT_EQ(made.status, 0) << made.err;
    const json clone = json::parse(made.out);
    const uint32_t copy = clone["id"].get<uint32_t>();
    EXPECT_NE(copy, id);
    ASSERT_EQ(s.list().size(), 2u);
    // Same content, same warp, moved by a whole number of pixels: every pixel of the
    // original's S shows again at the same place of the clone's S.
    const json o = list_entry(s.list(), id), c = list_entry(s.list(), copy);
    const Point oc = centroid_table(o), cc = centroid_table(c);
    EXPECT_NEAR(cc.first, 1300, 0.5);
    EXPECT_NEAR(cc.second, 650, 0.5);
    const auto img = s.settled_screenshot("op-clone");
    ASSERT_TRUE(img);
    int same = 0, total = 0;
    for (int dy = -60; dy <= 60; dy += 4)
        for (int dx = -80; dx <= 80; dx += 4, ++total) {
            const int ox = static_cast<int>(oc.first) + dx, oy = static_cast<int>(oc.second) + dy;
            const int cx = static_cast<int>(cc.first) + dx, cy = static_cast<int>(cc.second) + dy;
            if (img->at(ox, oy) == img->at(cx, cy)) ++same;
        }
    EXPECT_EQ(same, total) << "the clone's S differs from the original's";
    // And what both show is the window, not two bubbles that drew nothing alike.
    EXPECT_TRUE(shows_content_as_mapped(s, *img, id));
    EXPECT_TRUE(shows_content_as_mapped(s, *img, copy));
    // The pointer on the clone reaches the one client, at the point map predicts.
    const long px = std::lround(cc.first + 10), py = std::lround(cc.second + 5);
    const auto predicted = s.map(copy, static_cast<double>(px), static_cast<double>(py));
    ASSERT_TRUE(predicted && predicted->is_object());
    std::ostringstream steps;
    steps << "move " << px + 1 << " " << py << " move " << px << " " << py;
    ASSERT_EQ(s.pointer(steps.str()).status, 0);
    const auto got =
        eventdemo_motion(demo, (*predicted)["x"].get<double>(), (*predicted)["y"].get<double>());
    ASSERT_TRUE(got) << "no motion reached the client";
    EXPECT_NEAR(got->first, (*predicted)["x"].get<double>(), 0.02);
    EXPECT_NEAR(got->second, (*predicted)["y"].get<double>(), 0.02);
}

TEST(Operations, ACloneOfATerminalShowsTheSameTextAfterItRedraws) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string fifo = s.runtime_dir + "/more";
    s.run("mkfifo " + fifo);
    // The terminal prints a page, then another one when told to: the clone must follow.
    s.spawn("foot --app-id=cloned --window-size-pixels=600x400 sh -c 'i=0; while [ $i -lt 40 ]; do "
            "i=$((i+1)); "
            "echo first page line $i; done; read x < " +
            fifo +
            "; i=0; while [ $i -lt 40 ]; do i=$((i+1)); echo second page, line $i; done; exec "
            "sleep 600'");
    const auto b = s.wait_bubble("cloned");
    ASSERT_TRUE(b);
    const std::string id = std::to_string((*b)["id"].get<uint32_t>());
    ASSERT_EQ(s.ctl("move " + id + " 480 540").status, 0);
    const CommandResult made = s.ctl("--json clone " + id + " 1440 540");
    ASSERT_EQ(made.status, 0) << made.err;
    std::optional<Image> first;
    const auto compare = [&](const std::string& shot) {
        const auto img = s.settled_screenshot(shot, 3);
        if (!first) first = img;
        if (!img) return -1.0;
        int same = 0, total = 0, text = 0;
        for (int dy = -140; dy <= 140; dy += 2)
            for (int dx = -210; dx <= 210; dx += 2, ++total) {
                const uint32_t a = img->at(480 + dx, 540 + dy), c = img->at(1440 + dx, 540 + dy);
                if (a == c) ++same;
                if (a != img->at(480, 540 - 150)) ++text;
            }
        EXPECT_GT(text, total / 50) << shot << ": no text in S to compare";
        return static_cast<double>(same) / total;
    };
    // Identical but for the rounding of float vertices a thousand pixels apart.
    EXPECT_GE(compare("op-clone-text-1"), 0.999) << "the clone's S differs from the original's";
    ASSERT_TRUE(first);
    s.run("echo go > " + fifo);
    // The original shows the second page before the two are compared again.
    ASSERT_TRUE(wait_until(
        [&] {
            const auto now = s.screenshot("op-clone-text-redrawn");
            if (!now) return false;
            int changed = 0;
            for (int dy = -140; dy <= 140; dy += 4)
                for (int dx = -210; dx <= 210; dx += 4)
                    changed += now->at(480 + dx, 540 + dy) != first->at(480 + dx, 540 + dy);
            return changed > 200;
        },
        10))
        << "the terminal never showed its second page";
    EXPECT_GE(compare("op-clone-text-2"), 0.999) << "after the client redrew, the clone differs";
}

TEST(Operations, ThreePastesOfACutBubbleGiveThreeBubblesOfItsContent) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    EXPECT_EQ(s.ctl("paste").status, 1) << "an empty cut buffer";
    Process& term = s.spawn(coordinate_app("pasted", "500x340"));
    const auto b = s.wait_bubble("pasted");
    ASSERT_TRUE(b);
    const std::string id = std::to_string((*b)["id"].get<uint32_t>());
    EXPECT_EQ(s.ctl("cut 999").status, 1);
    ASSERT_EQ(s.ctl("cut " + id).status, 0);
    EXPECT_TRUE(s.list().empty());
    EXPECT_TRUE(term.alive()) << "a cut client keeps running";
    const Point places[3] = {{400, 300}, {1200, 300}, {800, 780}};
    for (const auto& [x, y] : places) {
        std::ostringstream args;
        args << "paste " << x << " " << y;
        ASSERT_EQ(s.ctl(args.str()).status, 0);
    }
    const json l = s.list();
    ASSERT_EQ(l.size(), 3u);
    for (const auto& p : l) EXPECT_EQ(p["app_id"], "pasted");
    // All three show the same S, pixel for pixel but for the rounding of the sampler at
    // places a whole number of pixels apart (a level or two in a gradient).
    const auto img = s.settled_screenshot("op-paste");
    ASSERT_TRUE(img);
    const auto alike = [](uint32_t p, uint32_t q) {
        for (int shift : {0, 8, 16})
            if (std::abs(int(p >> shift & 0xff) - int(q >> shift & 0xff)) > 2) return false;
        return true;
    };
    int same = 0, total = 0;
    for (int dy = -100; dy <= 100; dy += 3)
        for (int dx = -150; dx <= 150; dx += 3, ++total) {
            const uint32_t a0 = img->at(400 + dx, 300 + dy);
            if (alike(a0, img->at(1200 + dx, 300 + dy)) && alike(a0, img->at(800 + dx, 780 + dy)))
                ++same;
        }
    EXPECT_GE(same, total * 999 / 1000);
    // Each shows the window itself, as its own map says.
    for (const auto& p : l) EXPECT_TRUE(shows_content_as_mapped(s, *img, p["id"].get<uint32_t>()));
    // The client dies: its bubbles go, and so does its place in the cut buffer.
    term.signal(SIGKILL);
    EXPECT_TRUE(s.wait_list([](const json& x) { return x.empty(); }));
    EXPECT_EQ(s.ctl("paste").status, 1);
}

TEST(Operations, SwapAndCycleGiveBubblesOtherContents) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // Two windows told apart by their marker colour.
    constexpr uint32_t left_marker = 60, right_marker = 200;
    s.spawn(coordinate_app("left", "500x340", left_marker));
    const auto a = s.wait_bubble("left");
    ASSERT_TRUE(a);
    s.spawn(coordinate_app("right", "640x420", right_marker));
    const auto b = s.wait_bubble("right");
    ASSERT_TRUE(b);
    const std::string ia = std::to_string((*a)["id"].get<uint32_t>()),
                      ib = std::to_string((*b)["id"].get<uint32_t>());
    ASSERT_EQ(s.ctl("swap " + ia + " " + ib).status, 0);
    json first = list_entry(s.list(), (*a)["id"].get<uint32_t>()),
         second = list_entry(s.list(), (*b)["id"].get<uint32_t>());
    EXPECT_EQ(first["app_id"], (*b)["app_id"]);
    EXPECT_EQ(second["app_id"], "left");
    EXPECT_EQ(first["pose"], (*a)["pose"]) << "each bubble keeps its place";
    EXPECT_EQ(first["content"]["width"], (*b)["content"]["width"])
        << "the geometry follows the new content";
    const uint32_t id_a = (*a)["id"].get<uint32_t>(), id_b = (*b)["id"].get<uint32_t>();
    const auto swapped = s.settled_screenshot("op-swap");
    ASSERT_TRUE(swapped);
    EXPECT_TRUE(shows_content_as_mapped(s, *swapped, id_a, right_marker))
        << "the first bubble shows the second window";
    EXPECT_TRUE(shows_content_as_mapped(s, *swapped, id_b, left_marker))
        << "the second bubble shows the first window";
    EXPECT_EQ(s.ctl("swap " + ia + " " + ia).status, 1);
    EXPECT_EQ(s.ctl("swap " + ia).status, 1);
    // Cycling the first bubble shows the next content on the table: the first window again.
    ASSERT_EQ(s.ctl("cycle " + ia).status, 0);
    EXPECT_EQ(list_entry(s.list(), id_a)["app_id"], "left");
    EXPECT_TRUE(shows_content_as_mapped(s, "op-cycle", id_a, left_marker));
}

TEST(Operations, UndoRestoresTheStateBeforeTheLastOperation) {
    Fixture f;
    ASSERT_NE(f.id, 0u) << f.s.compositor().err();
    EXPECT_EQ(f.s.ctl("undo " + f.sid()).status, 1) << "nothing to undo yet";
    ASSERT_EQ(f.s.ctl("vdelta " + f.sid() + " 3").status, 0);
    ASSERT_EQ(f.s.ctl("undo " + f.sid()).status, 0);
    EXPECT_EQ(list_entry(f.s.list(), f.id)["vdelta"], f.before["vdelta"]);
    EXPECT_EQ(list_entry(f.s.list(), f.id)["outline"], f.before["outline"]);
    ASSERT_EQ(f.s.ctl("move " + f.sid() + " 300 300").status, 0);
    ASSERT_EQ(f.s.ctl("undo " + f.sid()).status, 0);
    EXPECT_EQ(list_entry(f.s.list(), f.id)["pose"], f.before["pose"]);
    EXPECT_EQ(f.s.ctl("undo " + f.sid()).status, 1) << "one level only";
}

TEST(Operations, AnAnnotationDrawnOnOneBubbleAppearsWarpedOnItsClone) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn("foot --app-id=noted --window-size-pixels=600x400 sh -c 'exec sleep 600'");
    const auto b = s.wait_bubble("noted");
    ASSERT_TRUE(b);
    const std::string id = std::to_string((*b)["id"].get<uint32_t>());
    ASSERT_EQ(s.ctl("move " + id + " 480 540").status, 0);
    ASSERT_EQ(s.ctl("--json clone " + id + " 1440 540").status, 0);
    // A green stroke across the original's S, from well inside it into its context ring.
    const std::string stroke = s.runtime_dir + "/stroke.json";
    std::ofstream(stroke) << "[[380, 540], [480, 540], [560, 540], [690, 540]]";
    const CommandResult drawn =
        s.ctl("annotate " + id + " " + stroke + " --width 8 --colour 0x00ff00");
    ASSERT_EQ(drawn.status, 0) << drawn.err;
    EXPECT_EQ(list_entry(s.list(), (*b)["id"].get<uint32_t>())["annotations"], 1);
    auto img = s.settled_screenshot("op-annotate");
    ASSERT_TRUE(img);
    // In S the warp is the identity: the stroke is where it was drawn, on both bubbles.
    EXPECT_EQ(img->at(480, 540), 0x00ff00u);
    EXPECT_EQ(img->at(1440, 540), 0x00ff00u) << "the clone does not show the annotation";
    EXPECT_EQ(img->at(1400, 540), 0x00ff00u);
    EXPECT_NE(img->at(1440, 560), 0x00ff00u) << "the stroke is 8 pixels wide, not more";
    // Beyond S, in the context ring, the stroke is compressed with the content: it still
    // reaches towards the outline on the clone as on the original.
    int original = 0, clone = 0;
    for (int x = 600; x < 720; ++x) original += img->at(x, 540) == 0x00ff00u;
    for (int x = 1560; x < 1680; ++x) clone += img->at(x, 540) == 0x00ff00u;
    EXPECT_GT(original, 10);
    EXPECT_EQ(original, clone);
    EXPECT_EQ(s.ctl("annotate " + id + " " + stroke + " --width 0").status, 1);
    std::ofstream(s.runtime_dir + "/off.json") << "[[5, 5], [20, 5]]";
    EXPECT_EQ(s.ctl("annotate " + id + " " + s.runtime_dir + "/off.json").status, 1)
        << "a stroke off the bubble";
    ASSERT_EQ(s.ctl("clear-annotations " + id).status, 0);
    img = s.settled_screenshot("op-annotate-cleared");
    ASSERT_TRUE(img);
    EXPECT_NE(img->at(480, 540), 0x00ff00u);
    EXPECT_NE(img->at(1440, 540), 0x00ff00u);
}

TEST(Operations, DeletingTheLastBubbleOfAClientAsksItToClose) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& term = s.spawn("foot --app-id=doomed sh -c 'exec sleep 600'");
    const auto b = s.wait_bubble("doomed");
    ASSERT_TRUE(b);
    const std::string id = std::to_string((*b)["id"].get<uint32_t>());
    const CommandResult made = s.ctl("--json clone " + id);
    ASSERT_EQ(made.status, 0) << made.err;
    const std::string copy = std::to_string(json::parse(made.out)["id"].get<uint32_t>());
    EXPECT_EQ(s.ctl("delete 999 " + copy).status, 1) << "one unknown id: nothing is deleted";
    EXPECT_EQ(s.list().size(), 2u);
    ASSERT_EQ(s.ctl("delete " + copy).status, 0);
    EXPECT_EQ(s.list().size(), 1u);
    EXPECT_TRUE(term.alive()) << "a clone's deletion must not close the client";
    ASSERT_EQ(s.ctl("delete " + id).status, 0);
    EXPECT_TRUE(s.list().empty());
    EXPECT_TRUE(term.wait(10)) << "the client was not asked to close";
}

TEST(Operations, WithLastBubbleHideTheClientStaysRunning) {
    Session s("last-bubble hide\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& term = s.spawn("foot --app-id=hidden sh -c 'exec sleep 600'");
    const auto b = s.wait_bubble("hidden");
    ASSERT_TRUE(b);
    ASSERT_EQ(s.ctl("delete " + std::to_string((*b)["id"].get<uint32_t>())).status, 0);
    EXPECT_TRUE(s.list().empty());
    // The client is still there to be shown again: a traced curve takes it (not a light).
    const std::string curve = s.runtime_dir + "/curve.json";
    std::ofstream(curve) << "[[800,400],[1100,400],[1100,650],[800,650]]";
    const CommandResult made = s.ctl("--json instantiate " + curve);
    ASSERT_EQ(made.status, 0) << made.err;
    EXPECT_EQ(json::parse(made.out)["app_id"], "hidden");
    EXPECT_TRUE(term.alive());
}

TEST(Operations, MeshAndUnmapDescribeTheWarpAsDrawn) {
    Fixture f;
    ASSERT_NE(f.id, 0u) << f.s.compositor().err();
    const CommandResult r = f.s.ctl("--json mesh " + f.sid());
    ASSERT_EQ(r.status, 0) << r.err;
    const json mesh = json::parse(r.out);
    const size_t n = static_cast<size_t>(mesh["width"].get<int>() * mesh["height"].get<int>());
    ASSERT_EQ(mesh["content"].size(), n);
    ASSERT_EQ(mesh["table"].size(), n);
    EXPECT_EQ(mesh["flipped_triangles"], 0);
    // unmap (content → table) of a grid vertex gives the mesh's table point.
    const size_t k = n / 2 + 3;
    std::ostringstream args;
    args << "--json unmap " << f.id << " " << mesh["content"][k][0].get<double>() << " "
         << mesh["content"][k][1].get<double>();
    const json back = json::parse(f.s.ctl(args.str()).out);
    EXPECT_NEAR(back["x"].get<double>(), mesh["table"][k][0].get<double>(), 1e-3);
    EXPECT_NEAR(back["y"].get<double>(), mesh["table"][k][1].get<double>(), 1e-3);
}

TEST(Operations, ATracedCurveBecomesABubbleOfAnUnassignedContent) {
    Session s("last-bubble hide\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string curve = s.runtime_dir + "/curve.json";
    {
        std::ofstream out(curve);
        out << "[";
        for (int k = 0; k < 64; ++k) {
            const double a = 2 * 3.14159265358979 * k / 64;
            out << (k ? "," : "") << "[" << 900 + 220 * std::cos(a) << ","
                << 520 + 140 * std::sin(a) << "]";
        }
        out << "]";
    }
    // No unassigned content yet: the traced bubble is a light (paper 6.3), and deleted it
    // goes out rather than waiting hidden.
    const CommandResult light = s.ctl("--json instantiate " + curve);
    ASSERT_EQ(light.status, 0) << light.err;
    EXPECT_EQ(json::parse(light.out)["kind"], "light");
    ASSERT_EQ(
        s.ctl("delete " + std::to_string(json::parse(light.out)["id"].get<uint32_t>())).status, 0);
    s.spawn(coordinate_app("traced"));
    const auto b = s.wait_bubble("traced");
    ASSERT_TRUE(b);
    ASSERT_EQ(s.ctl("delete " + std::to_string((*b)["id"].get<uint32_t>())).status, 0);
    ASSERT_TRUE(s.list().empty());
    const std::string bowtie = s.runtime_dir + "/bowtie.json";
    std::ofstream(bowtie) << "[[800,400],[1000,600],[1000,400],[800,600]]";
    EXPECT_EQ(s.ctl("instantiate " + bowtie).status, 1);
    EXPECT_TRUE(s.list().empty()) << "a refused curve makes no bubble";
    const CommandResult made = s.ctl("--json instantiate " + curve);
    ASSERT_EQ(made.status, 0) << made.err;
    const json n = json::parse(made.out);
    EXPECT_EQ(n["app_id"], "traced");
    // S is the traced curve, on the table where it was traced (the points are resampled).
    double worst = 0;
    for (const auto& p : n["shape_table"]) {
        const double dx = (p[0].get<double>() - 900) / 220, dy = (p[1].get<double>() - 520) / 140;
        worst = std::max(worst, std::abs(std::hypot(dx, dy) - 1) * 140);
    }
    EXPECT_LT(worst, 2.0) << "S is not the traced curve";
    EXPECT_TRUE(shows_content_as_mapped(s, "op-instantiate", n["id"].get<uint32_t>()))
        << "the traced bubble shows the hidden window";
    const CommandResult again = s.ctl("--json instantiate " + curve);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(json::parse(again.out)["kind"], "light") << "the only unassigned content is taken";
}

TEST(Operations, EveryOperationRefusesAnUnknownBubble) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string file = s.runtime_dir + "/s.json";
    std::ofstream(file) << "[[1,1],[5,1],[5,5]]";
    for (const std::string& args : std::vector<std::string>{"edit 999 1 2 3 4",
                                                            "shape 999 " + file,
                                                            "align 999 --dx 1",
                                                            "focus 999 1 1",
                                                            "vdelta 999 1",
                                                            "ddelta 999 10",
                                                            "mode 999 distance",
                                                            "move 999 5 5",
                                                            "rotate 999 5",
                                                            "scale 999 2",
                                                            "raise 999",
                                                            "lower 999",
                                                            "clone 999",
                                                            "delete 999",
                                                            "cut 999",
                                                            "cycle 999",
                                                            "undo 999",
                                                            "swap 999 998",
                                                            "mesh 999",
                                                            "aspect 999 2",
                                                            "push 999 1 1",
                                                            "group 999 998",
                                                            "ungroup 999",
                                                            "pin 999 on",
                                                            "light set 999 --intensity 1",
                                                            "annotate 999 " + file,
                                                            "clear-annotations 999"}) {
        const CommandResult r = s.ctl(args);
        EXPECT_EQ(r.status, 1) << args;
        EXPECT_NE(r.err.find("no bubble 999"), std::string::npos) << args << ": " << r.err;
    }
    EXPECT_TRUE(s.compositor().alive());
}

} // namespace
} // namespace bubbles::test

namespace bubbles::test {

// Paper 4.2: a bubble of light, shaped and moved like any other; its colour and intensity
// can be changed; bad values are refused.
TEST(Operations, ALightBubbleShowsItsColourAndIntensity) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const CommandResult made = s.ctl("--json light new 700 500 --colour 16764006 --intensity 0.8");
    ASSERT_EQ(made.status, 0) << made.err;
    const json light = json::parse(made.out);
    EXPECT_EQ(light["kind"], "light");
    const std::string id = std::to_string(light["id"].get<uint32_t>());
    const Point centre = centroid_table(light);
    EXPECT_NEAR(centre.first, 700, 1);
    EXPECT_NEAR(centre.second, 500, 1);
    const auto channel = [](uint32_t rgb, int shift) { return int((rgb >> shift) & 0xff); };
    const auto expect_colour = [&](const Image& shot, uint32_t rgb, const char* what) {
        const uint32_t got = shot.at(int(centre.first), int(centre.second));
        for (int shift : {16, 8, 0})
            EXPECT_NEAR(channel(got, shift), channel(rgb, shift), 2) << what << std::hex << got;
    };
    auto shot = s.settled_screenshot("op-light");
    ASSERT_TRUE(shot);
    expect_colour(*shot, 0xcca352, "0xffcc66 at 0.8: "); // 255·0.8, 204·0.8, 102·0.8
    // Outside its outline the table shows.
    const auto outline = polygon_of(light["outline"]);
    EXPECT_FALSE(polygon_contains(outline, centre.first + 400, centre.second));
    EXPECT_EQ(shot->at(int(centre.first) + 400, int(centre.second)), 0x202830u);

    ASSERT_EQ(s.ctl("light set " + id + " --colour 255 --intensity 1").status, 0);
    shot = s.settled_screenshot("op-light-blue");
    ASSERT_TRUE(shot);
    expect_colour(*shot, 0x0000ff, "set to blue: ");

    // Refused, and nothing changes.
    EXPECT_EQ(s.ctl("light new --colour 16777216").status, 1);
    EXPECT_EQ(s.ctl("light new --intensity 2").status, 1);
    EXPECT_EQ(s.ctl("light set " + id + " --intensity -1").status, 1);
    EXPECT_EQ(s.ctl("light set 999 --intensity 1").status, 1);
    EXPECT_EQ(s.list().size(), 1u);
    s.spawn("foot --app-id=notlight sh -c 'exec sleep 600'");
    const auto foot = s.wait_bubble("notlight");
    ASSERT_TRUE(foot);
    EXPECT_EQ(s.ctl("light set " + std::to_string((*foot)["id"].get<uint32_t>()) + " --intensity 1")
                  .status,
              1);
    // Deleted, it goes out.
    ASSERT_EQ(s.ctl("delete " + id).status, 0);
    EXPECT_EQ(s.list().size(), 1u);
    EXPECT_TRUE(s.compositor().alive());
}

} // namespace bubbles::test

namespace bubbles::test {

// Paper 6.2: changing a bubble's aspect ratio asks its client for a window of that shape.
TEST(Operations, AspectGivesTheWindowAnotherShapeAndTheBubbleFollows) {
    Fixture f("aspect", true);
    ASSERT_NE(f.id, 0u) << f.s.compositor().err();
    const double w0 = f.before["content"]["width"].get<double>();
    const double h0 = f.before["content"]["height"].get<double>();
    ASSERT_EQ(f.s.ctl("aspect " + f.sid() + " 2").status, 0);
    const auto wide = f.s.wait_list([&](const json& l) {
        for (const auto& b : l)
            if (b["id"] == f.id && b["content"].is_object())
                return b["content"]["width"].get<double>() / b["content"]["height"].get<double>() >
                       1.8;
        return false;
    });
    ASSERT_TRUE(wide) << "the client did not take the new shape";
    for (const auto& b : *wide)
        if (b["id"] == f.id) {
            const double w = b["content"]["width"].get<double>(),
                         h = b["content"]["height"].get<double>();
            EXPECT_NEAR(w / h, 2, 0.2);
            EXPECT_NEAR(w * h, w0 * h0, 0.1 * w0 * h0);
            EXPECT_TRUE(b["outline"].is_array());
        }
    EXPECT_TRUE(shows_content_as_mapped(f.s, "op-aspect", f.id))
        << "the bubble shows the window at its new shape";
    EXPECT_EQ(f.s.ctl("aspect " + f.sid() + " 0").status, 1);
    EXPECT_EQ(f.s.ctl("aspect " + f.sid() + " 50").status, 1);
    EXPECT_EQ(f.s.ctl("aspect 999 2").status, 1);
}

} // namespace bubbles::test
