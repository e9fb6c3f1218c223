// Every bubble operation of the control protocol, once: its name, its arguments (the keys of
// its JSON document, their kinds, which are required) and its help line. bubblectl reads its
// command line and writes its --help from here, the configuration's `bind` lines are checked
// against it, and the control server refuses a document that names a key the operation does
// not take. A plain library (no wlroots) so that bubblectl and the config parser share it.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace bubbles {

enum class ArgKind {
    id,              // a bubble id
    optional_id,     // a bubble id that may be left out (it then means the focused bubble)
    ids,             // one or more bubble ids, to the end of the command line
    number,          // a number
    optional_number, // a number that may be left out (with the ones after it)
    word,            // a word (one of `choices` when it has them)
    points_file,     // a JSON file of [[x, y], ...]: the document holds the points
    path,            // a file the compositor reads
    optional_path,   // a file the compositor reads; may be left out
    rest,            // the rest of the command line, as one string
};

struct OperationArg {
    const char* key;
    ArgKind kind;
    const char* choices = nullptr; // for words: "on|off"; null for any word
};

// What a key binding fills in for the bubble it acts on; none: the operation is not bound.
enum class BindTarget {
    none,
    focused_bubble,  // "id": the focused bubble
    focused_bubbles, // "ids": [the focused bubble]
    pointer,         // "x", "y": where the pointer is
    session,         // nothing: it acts on the session
};

struct OperationSpec {
    const char* name; // the document's "op"
    const char* synopsis;
    const char* summary;
    std::vector<OperationArg> positional;
    std::vector<const char*> named = {}; // --KEY NUMBER options, each optional
    BindTarget bind = BindTarget::none;

    bool takes(std::string_view key) const;
    // The arguments a `bind` line gives after the action's name: the positional ones the
    // binding does not fill in itself, then the named ones, all as words.
    std::vector<OperationArg> binding_args() const;
    // How many of binding_args() a binding must give.
    size_t required_binding_args() const;
};

// Every operation, in the order bubblectl --help lists them.
const std::vector<OperationSpec>& operation_schema();
// The named operation; null for an unknown one.
const OperationSpec* find_operation_spec(std::string_view name);

bool is_optional(ArgKind kind);
// Whether a word is one of "a|b|c" (any word when there are no choices).
bool is_choice(const char* choices, const std::string& word);

// Empty when every word argument of the document is one of its choices; otherwise what is
// wrong ("'pin' wants on or off, not 'maybe'").
std::string check_choices(const OperationSpec& op, const nlohmann::json& doc);

// A shape or stroke file holds at most this many points (the operations refuse more).
inline constexpr size_t max_file_points = 10000;

// bubblectl's command line after the operation's name, as the operation's document; false
// with a message saying what is wrong. Points files are read here, paths made absolute (the
// compositor reads them from its own working directory).
bool document_from_words(const OperationSpec& op, const std::vector<std::string>& words,
                         nlohmann::json& doc, std::string& error);

// A binding's words (checked by check_binding_words) as the operation's document, less the
// bubble or place the binding fills in when it runs.
nlohmann::json document_from_binding(const OperationSpec& op,
                                     const std::vector<std::string>& words);
// Empty when the words suit the operation's binding_args(); otherwise what is wrong.
std::string check_binding_words(const OperationSpec& op, const std::vector<std::string>& words);

} // namespace bubbles
