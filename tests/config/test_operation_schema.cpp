// The operation schema as bubblectl's command line and the configuration's `bind` lines read
// it: every operation, walked from the schema, parses in both, into documents that name only
// the keys the operation takes and every key it needs.
#include "compositor/config/config.hpp"
#include "compositor/control/operation_schema.hpp"
#include "tests/support/operation_samples.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

namespace bubbles {
namespace {

using nlohmann::json;

// Every key of the document is the operation's, and each argument it must have is there.
void expect_document_fits(const OperationSpec& op, const json& doc, const std::string& context) {
    EXPECT_EQ(doc.value("op", ""), op.name) << context;
    for (const auto& [key, value] : doc.items())
        EXPECT_TRUE(key == "op" || op.takes(key)) << context << ": '" << key << "'";
    for (const auto& a : op.positional) {
        if (!is_optional(a.kind)) {
            EXPECT_TRUE(doc.contains(a.key)) << context << ": " << a.key;
        }
    }
}

test::SampleValues samples() {
    test::SampleValues v;
    v.points_file = testing::TempDir() + "schema-triangle.json";
    std::ofstream(v.points_file) << "[[10, 10], [90, 10], [50, 80]]";
    return v;
}

TEST(OperationSchema, EveryOperationHasAUniqueNameAHelpLineAndArgumentsInOrder) {
    std::set<std::string> names;
    for (const auto& op : operation_schema()) {
        EXPECT_TRUE(names.insert(op.name).second) << op.name;
        EXPECT_GT(std::string(op.synopsis).size(), 0u) << op.name;
        EXPECT_GT(std::string(op.summary).size(), 0u) << op.name;
        // Nothing required after something optional, and a list of ids or the rest of the
        // line only at the end.
        bool optional_seen = false;
        for (size_t i = 0; i < op.positional.size(); ++i) {
            const ArgKind k = op.positional[i].kind;
            if (is_optional(k)) {
                optional_seen = true;
            } else {
                EXPECT_FALSE(optional_seen) << op.name << ": " << op.positional[i].key;
            }
            if (k == ArgKind::ids || k == ArgKind::rest) {
                EXPECT_EQ(i + 1, op.positional.size()) << op.name;
            }
        }
    }
    EXPECT_GE(names.size(), 50u);
}

TEST(OperationSchema, BubblectlsCommandLineOfEveryOperationIsADocumentOfItsKeys) {
    const test::SampleValues v = samples();
    for (const auto& op : operation_schema())
        for (bool all : {false, true}) {
            const auto words = test::sample_words(op, v, all);
            json doc;
            std::string error;
            ASSERT_TRUE(document_from_words(op, words, doc, error)) << op.name << ": " << error;
            expect_document_fits(op, doc, std::string(op.name) + (all ? " (all)" : ""));
            if (all) {
                for (const char* n : op.named) {
                    EXPECT_TRUE(doc.contains(n)) << op.name << " " << n;
                }
            }
        }
}

TEST(OperationSchema, ACommandLineMissingAnArgumentOrGivingAnUnknownOptionIsRefused) {
    const test::SampleValues v = samples();
    for (const auto& op : operation_schema()) {
        json doc;
        std::string error;
        auto words = test::sample_words(op, v, false);
        if (!words.empty() && !op.positional.empty() && op.positional.back().kind != ArgKind::ids) {
            words.pop_back();
            EXPECT_FALSE(document_from_words(op, words, doc, error)) << op.name;
        }
        words = test::sample_words(op, v, true);
        words.push_back("--no-such-option");
        words.push_back("1");
        if (op.positional.empty() || (op.positional.back().kind != ArgKind::rest &&
                                      op.positional.back().kind != ArgKind::ids)) {
            EXPECT_FALSE(document_from_words(op, words, doc, error)) << op.name;
        }
    }
}

TEST(OperationSchema, AWordNotAmongAnArgumentsChoicesIsRefusedAsItIsRead) {
    for (const auto& op : operation_schema())
        for (const auto& a : op.positional) {
            if (!a.choices) continue;
            json doc = {{"op", op.name}};
            doc[a.key] = "sideways";
            EXPECT_EQ(check_choices(op, doc).rfind("'" + std::string(op.name) + "' wants ", 0), 0u)
                << op.name;
            doc[a.key] = test::sample_word(a, test::SampleValues());
            EXPECT_EQ(check_choices(op, doc), "") << op.name;
        }
    json doc;
    std::string error;
    EXPECT_FALSE(document_from_words(*find_operation_spec("pin"), {"3", "maybe"}, doc, error));
    EXPECT_EQ(error, "'pin' wants on or off, not 'maybe'");
    EXPECT_FALSE(document_from_words(*find_operation_spec("mode"), {"3", "round"}, doc, error));
    EXPECT_EQ(error, "'mode' wants potential, distance or convex, not 'round'");
    // A place is x and y: a binding giving x alone is refused when it is read.
    const Config c = Config::parse("bind Super+c clone 100\nbind Super+v clone 100 200\n", "xy");
    ASSERT_EQ(c.problems.size(), 1u);
    EXPECT_EQ(c.problems[0].text(), "xy:1: 'clone' takes x and y together");
    EXPECT_EQ(c.bindings.size(), 1u);
}

TEST(OperationSchema, EveryBindableOperationParsesAsABindLineAndRunsAsItsDocument) {
    const test::SampleValues v = samples();
    size_t bindable = 0;
    for (const auto& op : operation_schema()) {
        if (op.bind == BindTarget::none || op.bind == BindTarget::session) continue;
        ++bindable;
        for (bool all : {false, true}) {
            const auto words = test::sample_binding_words(op, v, all);
            std::string line = std::string("bind Super+F5 ") + op.name;
            for (const auto& w : words) line += " " + w;
            const Config c = Config::parse(line + "\n", "schema");
            ASSERT_TRUE(c.problems.empty()) << line << ": " << c.problems[0].text();
            ASSERT_EQ(c.bindings.size(), 1u) << line;
            const BindingAction& a = c.bindings[0].action;
            EXPECT_EQ(a.operation, op.name) << line;
            // What the binding fills in when it runs, then the document must fit.
            json doc = document_from_binding(op, a.args);
            if (op.bind == BindTarget::focused_bubble) doc["id"] = 1;
            if (op.bind == BindTarget::focused_bubbles) doc["ids"] = {1};
            if (op.bind == BindTarget::pointer) doc["x"] = doc["y"] = 0;
            expect_document_fits(op, doc, line);
        }
        // One argument too many is refused, with the line.
        auto words = test::sample_binding_words(op, v, true);
        words.push_back("1");
        std::string line = std::string("bind Super+F5 ") + op.name;
        for (const auto& w : words) line += " " + w;
        const Config c = Config::parse(line + "\n", "schema");
        ASSERT_EQ(c.problems.size(), 1u) << line;
        EXPECT_EQ(c.problems[0].text().rfind("schema:1: '" + std::string(op.name) + "' takes", 0),
                  0u)
            << c.problems[0].text();
    }
    EXPECT_GE(bindable, 20u);
}

TEST(OperationSchema, TheSessionActionsOfBindLinesAreOperationsOfTheSchema) {
    const Config c = Config::defaults();
    ASSERT_FALSE(c.bindings.empty());
    for (const auto& b : c.bindings) {
        const OperationSpec* op = find_operation_spec(b.action.operation);
        ASSERT_NE(op, nullptr) << b.keys << ": " << b.action.operation;
        EXPECT_NE(op->bind, BindTarget::none) << b.keys;
        EXPECT_TRUE(check_binding_words(*op, b.action.args).empty()) << b.keys;
    }
}

} // namespace
} // namespace bubbles

namespace bubbles {
namespace {

// The control fuzzer's seeds, a file each (one document, so that an input of the fuzzer
// starts as one cheap operation and grows from there): every operation of the schema with its
// required arguments ("schema-NAME"), and again with all of them ("schema-NAME-all"; "id" n
// is the fuzzer's n-th bubble).
std::map<std::string, std::string> fuzz_seeds() {
    std::map<std::string, std::string> out;
    for (const auto& op : operation_schema()) {
        std::string base = std::string("schema-") + op.name;
        std::replace(base.begin(), base.end(), ' ', '-');
        std::string last;
        for (bool all : {false, true}) {
            json doc = {{"op", op.name}};
            for (const auto& a : op.positional) {
                if (is_optional(a.kind) && !all) break;
                switch (a.kind) {
                case ArgKind::id:
                case ArgKind::optional_id:
                    doc[a.key] = 0;
                    break;
                case ArgKind::ids:
                    doc[a.key] = {0, 1};
                    break;
                case ArgKind::number:
                case ArgKind::optional_number:
                    doc[a.key] = 1.5;
                    break;
                case ArgKind::points_file:
                    doc[a.key] = {{20, 20}, {180, 20}, {100, 160}};
                    break;
                default:
                    doc[a.key] = test::sample_word(a, test::SampleValues());
                }
            }
            if (all)
                for (const char* n : op.named) doc[n] = 1;
            const std::string text = doc.dump() + "\n";
            if (text != last) out[all ? base + "-all" : base] = text;
            last = text;
        }
    }
    return out;
}

// libFuzzer's dictionary for it: the operations' names and argument keys as JSON strings.
std::string fuzz_dictionary() {
    std::set<std::string> words = {"op"};
    for (const auto& op : operation_schema()) {
        words.insert(op.name);
        for (const auto& a : op.positional) words.insert(a.key);
        for (const char* n : op.named) words.insert(n);
    }
    std::string out = "# Generated from the operation schema (OperationSchema.* checks it).\n";
    for (const auto& w : words) out += "\"\\\"" + w + "\\\"\"\n";
    return out;
}

std::string file_text(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(OperationSchema, TheControlFuzzersSeedsAndDictionaryAreTheSchemas) {
    // A new operation or argument reaches the fuzzer: the files are written from the schema
    // (BUBBLES_WRITE_FUZZ_SEEDS=1 writes them) and must match it.
    namespace fs = std::filesystem;
    const fs::path corpus = fs::path(BUBBLES_FUZZ_DIR) / "corpus" / "control";
    const std::string dict = std::string(BUBBLES_FUZZ_DIR) + "/control.dict";
    const auto seeds = fuzz_seeds();
    const auto written = [&] {
        std::set<std::string> names;
        for (const auto& entry : fs::directory_iterator(corpus))
            if (entry.path().filename().string().starts_with("schema-"))
                names.insert(entry.path().filename().string());
        return names;
    };
    if (std::getenv("BUBBLES_WRITE_FUZZ_SEEDS")) {
        for (const auto& name : written()) fs::remove(corpus / name);
        for (const auto& [name, text] : seeds) std::ofstream(corpus / name) << text;
        std::ofstream(dict) << fuzz_dictionary();
    }
    std::set<std::string> expected;
    for (const auto& [name, text] : seeds) {
        expected.insert(name);
        EXPECT_EQ(file_text(corpus / name), text)
            << name << ": write the seeds with BUBBLES_WRITE_FUZZ_SEEDS=1";
    }
    EXPECT_EQ(written(), expected) << "write the seeds with BUBBLES_WRITE_FUZZ_SEEDS=1";
    EXPECT_EQ(file_text(dict), fuzz_dictionary()) << "write them with BUBBLES_WRITE_FUZZ_SEEDS=1";
    // Each seed is a document its operation takes.
    for (const auto& [name, text] : seeds) {
        const json doc = json::parse(text);
        const OperationSpec* op = find_operation_spec(doc["op"].get<std::string>());
        ASSERT_NE(op, nullptr) << name;
        expect_document_fits(*op, doc, name);
    }
}

} // namespace
} // namespace bubbles
