// The operation schema on the real compositor: every operation, walked from the schema, is
// taken by bubblectl and by the control server (an answer, or a refusal that is not about
// its arguments), bubblectl's help lists each, and a key binding runs the same operation.
#include "harness.hpp"
#include "tests/support/operation_samples.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace bubbles::test {
namespace {

// A light bubble to act on: its id.
std::string new_light(Session& s, double x, double y) {
    const CommandResult r =
        s.run(bubblectl() + " --json light new " + std::to_string(x) + " " + std::to_string(y));
    EXPECT_EQ(r.status, 0) << r.err;
    const json made = json::parse(r.out, nullptr, false);
    return made.is_object() ? std::to_string(made.value("id", 0u)) : "0";
}

// How wide a shape's points spread, in its own coordinates.
double shape_width(const json& shape) {
    double lo = 1e9, hi = -1e9;
    for (const auto& p : shape) {
        lo = std::min(lo, p[0].get<double>());
        hi = std::max(hi, p[0].get<double>());
    }
    return hi - lo;
}

TEST(OperationSchema, BubblectlAndTheControlServerTakeEveryOperationOfTheSchema) {
    Session s("xwayland off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const CommandResult help = s.run(bubblectl() + " --help");
    ASSERT_EQ(help.status, 0);
    for (const auto& op : operation_schema())
        EXPECT_NE(help.out.find(op.synopsis), std::string::npos) << op.synopsis;

    SampleValues v;
    v.points_file = s.runtime_dir + "/triangle.json";
    ASSERT_TRUE(write_text(v.points_file, "[[10, 10], [90, 10], [50, 80]]"));
    size_t done = 0, refused = 0;
    std::vector<const OperationSpec*> order;
    for (const auto& op : operation_schema())
        if (std::string(op.name) != "exit") order.push_back(&op);
    order.push_back(find_operation_spec("exit"));
    for (const OperationSpec* op : order)
        for (bool all : {false, true}) {
            if (std::string(op->name) == "exit" && !all) continue;
            // A clear table (repainting a growing pile would slow every call down).
            std::string on_table;
            for (const auto& b : s.list())
                on_table += " " + std::to_string(b["id"].get<uint32_t>());
            if (!on_table.empty()) s.run(bubblectl() + " delete" + on_table);
            // Two bubbles of their own for each operation (the last one may have deleted,
            // cut or closed what it was given).
            bool names_bubbles = false;
            for (const auto& a : op->positional)
                names_bubbles = names_bubbles || a.kind == ArgKind::id ||
                                a.kind == ArgKind::optional_id || a.kind == ArgKind::ids;
            if (names_bubbles) v.ids = {new_light(s, 500, 400), new_light(s, 1200, 600)};
            std::string command = bubblectl() + " --json " + op->name;
            for (const auto& w : sample_words(*op, v, all)) command += " " + w;
            if (std::string(op->name) == "exit") s.compositor_may_end();
            const CommandResult r = s.run(command);
            if (r.status == 0) {
                ++done;
                continue;
            }
            ++refused;
            ASSERT_EQ(r.status, 1) << command << ": " << r.err;
            const json answer = json::parse(r.out, nullptr, false);
            ASSERT_TRUE(answer.is_object()) << command << ": " << r.out << r.err;
            // Refused for what it was asked (no such output, no camera, a light that cannot be
            // fullscreen), never for how.
            EXPECT_NE(answer.value("code", ""), "invalid_argument")
                << command << ": " << answer.value("error", "");
            ASSERT_TRUE(s.compositor().alive()) << command;
        }
    // Most of them did what they were asked.
    EXPECT_GE(done, 70u) << refused << " refused";
    EXPECT_TRUE(s.compositor().wait(10)) << "exit did not end the session";
}

TEST(OperationSchema, AKeyBindingRunsItsOperationOnTheFocusedBubble) {
    Session s("xwayland off\n"
              "bind Super+F5 rotate 15\n"
              "bind Super+F6 align 40 0 1.5 0\n"
              "bind Super+F7 clone\n"
              "bind Super+F8 delete\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    const auto b = s.wait_bubble("gtk-buttons", 30);
    ASSERT_TRUE(b);
    ASSERT_TRUE(wait_until([&] { return app.out().find("ready") != std::string::npos; }, 15));
    ASSERT_TRUE(s.wait_list([](const json& l) { return l.size() == 1 && l[0]["focused"]; }, 10));
    const double angle = (*b)["pose"]["rotation"];
    ASSERT_EQ(s.run("wtype -M logo -k F5 -m logo").status, 0);
    const auto turned = s.wait_list(
        [&](const json& l) {
            return l.size() == 1 &&
                   std::abs(l[0]["pose"]["rotation"].get<double>() - angle - M_PI / 12) < 1e-3;
        },
        10);
    EXPECT_TRUE(turned) << s.list().dump();
    // Rectangle alignment with all four numbers: the content zoomed by 1.5 under S, so S
    // spans two thirds of the content it did.
    const double shape_w = shape_width((*b)["shape"]);
    ASSERT_EQ(s.run("wtype -M logo -k F6 -m logo").status, 0);
    EXPECT_TRUE(s.wait_list(
        [&](const json& l) {
            return l.size() == 1 && std::abs(shape_width(l[0]["shape"]) - shape_w / 1.5) < 1;
        },
        10))
        << s.list().dump();
    ASSERT_EQ(s.run("wtype -M logo -k F7 -m logo").status, 0);
    const auto cloned = s.wait_list([](const json& l) { return l.size() == 2; }, 10);
    ASSERT_TRUE(cloned) << s.list().dump();
    // The clone is focused now? Delete takes the focused bubble, whichever it is: one stays.
    ASSERT_EQ(s.run("wtype -M logo -k F8 -m logo").status, 0);
    const auto one = s.wait_list([](const json& l) { return l.size() == 1; }, 10);
    ASSERT_TRUE(one) << s.list().dump();
    EXPECT_TRUE(s.compositor().alive());
}

} // namespace
} // namespace bubbles::test
