// Command lines made from the operation schema: for each argument a value of its kind, so
// that a test walks every operation without naming one by hand.
#pragma once

#include "compositor/control/operation_schema.hpp"

#include <string>
#include <vector>

namespace bubbles::test {

struct SampleValues {
    std::vector<std::string> ids = {"1", "2"};        // bubbles that exist
    std::string points_file;                          // a JSON file of a small triangle
    std::string path = "/nonexistent/bubbles-sample"; // a file the operation reads
};

// A value for one argument: the first of its choices, a bubble, 1 for numbers.
inline std::string sample_word(const OperationArg& a, const SampleValues& v) {
    switch (a.kind) {
    case ArgKind::id:
    case ArgKind::optional_id:
        return v.ids.front();
    case ArgKind::number:
    case ArgKind::optional_number:
        return "1";
    case ArgKind::points_file:
        return v.points_file;
    case ArgKind::path:
    case ArgKind::optional_path:
        return v.path;
    case ArgKind::rest:
        return "true";
    case ArgKind::ids:
    case ArgKind::word:
        break;
    }
    if (a.choices) {
        const std::string all = a.choices;
        return all.substr(0, all.find('|'));
    }
    const std::string key = a.key;
    if (key == "target") return "next";
    if (key == "address") return "127.0.0.1:9";
    if (key == "name") return "NOSUCH-1";
    return "word";
}

// bubblectl's words after the operation's name: its required arguments, or (all) every
// positional and named one too.
inline std::vector<std::string> sample_words(const OperationSpec& op, const SampleValues& v,
                                             bool all) {
    std::vector<std::string> words;
    for (const auto& a : op.positional) {
        if (is_optional(a.kind) && !all) break;
        if (a.kind == ArgKind::ids)
            words.insert(words.end(), v.ids.begin(), v.ids.end());
        else
            words.push_back(sample_word(a, v));
    }
    if (all)
        for (const char* n : op.named) {
            words.push_back(std::string("--") + n);
            words.push_back("1");
        }
    return words;
}

// A `bind` line's words after the action's name.
inline std::vector<std::string> sample_binding_words(const OperationSpec& op, const SampleValues& v,
                                                     bool all) {
    std::vector<std::string> words;
    for (const auto& a : op.binding_args()) {
        if (is_optional(a.kind) && !all) break;
        words.push_back(sample_word(a, v));
    }
    return words;
}

} // namespace bubbles::test
