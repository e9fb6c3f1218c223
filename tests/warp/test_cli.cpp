// The warp command-line tools as a user runs them: real processes, real files.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct Outcome {
    int status;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("warp-cli-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path write(const std::string& name, const std::string& text) {
        const fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p;
    }

    Outcome run(const char* tool_env, const std::string& args) {
        const char* tool = std::getenv(tool_env);
        EXPECT_NE(tool, nullptr) << tool_env << " is not set";
        const std::string cmd = std::string(tool ? tool : "false") + " " + args + " >" +
                                (dir_ / "out").string() + " 2>" + (dir_ / "err").string();
        const int raw = std::system(cmd.c_str());
        return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir_ / "out"), slurp(dir_ / "err")};
    }

    std::string good_shape() {
        return write(
                   "shape.json",
                   R"({"rect":[400,300],"shape":[[120,90],[280,80],[300,200],[200,230],[110,190]]})")
            .string();
    }

    fs::path dir_;
};

bool one_line(const std::string& s) {
    return !s.empty() && s.find('\n') == s.size() - 1;
}

} // namespace

TEST_F(Cli, MapPrintsTheMesh) {
    const Outcome r =
        run("WARP_TOOL", "map --shape " + good_shape() + " --field 60x45 --grid 12x9 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["grid"], nlohmann::json::array({12, 9}));
    ASSERT_EQ(j["content"].size(), 108u);
    ASSERT_EQ(j["warped"].size(), 108u);
    EXPECT_EQ(j["outline"].size(), static_cast<size_t>(2 * 11 + 2 * 8));
    // Row by row: the second vertex is one column to the right of the first.
    EXPECT_DOUBLE_EQ(j["content"][1][0].get<double>(), 400.0 / 11);
    EXPECT_DOUBLE_EQ(j["content"][1][1].get<double>(), 0.0);
    // A vertex inside S keeps its place.
    const size_t centre = 4 * 12 + 6;
    EXPECT_EQ(j["content"][centre], j["warped"][centre]);
}

TEST_F(Cli, BothSolversAndModesRun) {
    for (const char* opts :
         {"--solver paper", "--solver fast", "--ddelta 20", "--mode convex", "--vdelta 1e6"}) {
        const Outcome r = run("WARP_TOOL", "map --shape " + good_shape() +
                                               " --field 40x30 --grid 10x8 --json " + opts);
        ASSERT_EQ(r.status, 0) << opts << ": " << r.err;
        EXPECT_EQ(nlohmann::json::parse(r.out)["warped"].size(), 80u);
    }
}

TEST_F(Cli, InvertMapsBackOrSaysNull) {
    const auto pts = write("pts.json", "[[200,150],[1,1],[-5,40]]");
    const Outcome r = run("WARP_TOOL", "invert --shape " + good_shape() + " --points " +
                                           pts.string() + " --vdelta 0.05 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.size(), 3u);
    EXPECT_NEAR(j[0][0].get<double>(), 200, 1e-6);
    EXPECT_NEAR(j[0][1].get<double>(), 150, 1e-6);
    EXPECT_TRUE(j[1].is_null());
    EXPECT_TRUE(j[2].is_null());
}

TEST_F(Cli, BadInputIsOneLineAndStatusTwo) {
    const std::string shape = good_shape();
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"map --shape " + write("a.json", "{not json").string(), "not valid JSON"},
        {"map --shape " + write("b.json", R"({"rect":[100,100],"shape":[[1,1],[2,2]]})").string(),
         "at least 3"},
        {"map --shape " +
             write("c.json", R"({"rect":[100,100],"shape":[[10,10],[90,90],[90,10],[10,90]]})")
                 .string(),
         "intersects itself"},
        {"map --shape " +
             write("d.json", R"({"rect":[100,100],"shape":[[10,10],[50,10],[90,10]]})").string(),
         "no area"},
        {"map --shape " +
             write("e.json", R"({"rect":[100,100],"shape":[[10,10],[150,10],[50,60]]})").string(),
         "not inside the rect"},
        {"map --shape " +
             write("f.json", R"({"rect":[100,-1],"shape":[[10,10],[50,10],[50,60]]})").string(),
         "rect"},
        {"map --shape " + write("g.json", R"({"shape":[[10,10],[50,10],[50,60]]})").string(),
         "missing \"rect\""},
        {"map --shape " +
             write("h.json", R"({"rect":[100,100],"shape":[[10,10],["x",10],[50,60]]})").string(),
         "pair of numbers"},
        {"map --shape /nonexistent/shape.json", "cannot open"},
        {"map", "--shape FILE.json is required"},
        {"map --shape " + shape + " --vdelta -2", "vdelta"},
        {"map --shape " + shape + " --vdelta nan", "finite"},
        {"map --shape " + shape + " --field 100", "--field"},
        {"map --shape " + shape + " --vdelta 1 --ddelta 2", "not both"},
        {"map --shape " + shape + " --solver magic", "--solver"},
        {"map --shape " + shape + " --frobnicate", "unknown option"},
        {"invert --shape " + shape, "--points"},
        {"invert --shape " + shape + " --points " + write("p.json", "[[1,2,3]]").string(),
         "pair of numbers"},
        {"transmogrify", "unknown command"},
    };
    for (const auto& [args, needle] : cases) {
        const Outcome r = run("WARP_TOOL", args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_TRUE(one_line(r.err)) << args << ": '" << r.err << "'";
        EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": '" << r.err << "'";
        EXPECT_TRUE(r.out.empty()) << args;
    }
}

TEST_F(Cli, BenchPrintsFiguresAsJson) {
    const Outcome r = run("WARP_BENCH", "--quick --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = nlohmann::json::parse(r.out);
    ASSERT_EQ(rows.size(), 12u); // 3 shapes × 2 solvers × cold/warm
    for (const auto& row : rows) {
        for (const char* key : {"field", "grid", "shape", "solver", "start", "solve_ms", "trace_ms",
                                "total_ms", "max_err_cells", "flipped"})
            EXPECT_TRUE(row.contains(key)) << key;
        EXPECT_EQ(row["field"], "100x75");
        EXPECT_GE(row["total_ms"].get<double>(), row["solve_ms"].get<double>());
        if (row["solver"] == "fast") {
            EXPECT_LE(row["max_err_cells"].get<double>(), 0.05) << row.dump();
        }
    }
}

TEST_F(Cli, TheExampleShapesMapWithoutFolds) {
    // data/shapes holds the demo shapes as files, for warp-tool and for users to start from.
    const char* dir = std::getenv("BUBBLES_SHAPES");
    ASSERT_NE(dir, nullptr);
    int shapes = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".json") continue;
        ++shapes;
        const std::string file = entry.path().string();
        const Outcome summary = run("WARP_TOOL", "map --shape " + file);
        ASSERT_EQ(summary.status, 0) << file << ": " << summary.err;
        EXPECT_NE(summary.out.find(", 0 flipped triangles"), std::string::npos)
            << file << ": " << summary.out;
        const Outcome mesh = run("WARP_TOOL", "map --shape " + file + " --json");
        ASSERT_EQ(mesh.status, 0) << file << ": " << mesh.err;
        const auto j = nlohmann::json::parse(mesh.out);
        EXPECT_EQ(j["warped"].size(), 40u * 30u) << file;
    }
    EXPECT_GE(shapes, 3);
}

TEST_F(Cli, VizWritesItsPictures) {
    const Outcome r =
        run("WARP_VIZ", "--demo star --field 60x45 --grid 20x15 --out " + (dir_ / "viz").string());
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* name : {"potential.png", "checkerboard.png", "vdelta.png", "modes.png"}) {
        const fs::path p = dir_ / "viz" / name;
        ASSERT_TRUE(fs::exists(p)) << name;
        EXPECT_GT(fs::file_size(p), 10000u) << name;
        EXPECT_EQ(slurp(p).substr(1, 3), "PNG") << name;
    }
    EXPECT_NE(r.out.find("pictures in"), std::string::npos);
}
