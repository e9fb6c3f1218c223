// The operations of the schema (control/operation_schema) by name: each reads its arguments
// from the document and runs the one Operations call that does the work (shared with the
// laser UI and the menus), so that control/commands only dispatches and answers.
#pragma once

#include "op_args.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace bubbles {

class Server;

// One operation document being run (control/commands), and what its handler leaves for the
// answer.
struct OpCall {
    OpCall(const nlohmann::json& document, Server& to)
        : doc(document)
        , args(document)
        , server(to) {}

    const nlohmann::json& doc;
    OpArgs args;
    Server& server;

    OpError error;                        // the operation refused (or an argument was bad)
    bool bad_argument = false;            // the error is an argument's
    uint32_t id = 0;                      // the bubble whose JSON answers
    std::optional<nlohmann::json> answer; // a document of its own instead
    std::optional<std::string> refused;   // refused before anything ran
    bool unknown_bubble = false;          // refused for want of the bubble

    // Runs the operation, unless an argument was bad.
    template <class Operation> void run(Operation&& operation) {
        if (!args.error().empty()) {
            error = args.error();
            bad_argument = true;
            return;
        }
        error = operation();
    }
};

using OpHandler = void (*)(OpCall&);

// The handler of the named operation; null for an unknown one.
OpHandler find_operation(std::string_view name);

} // namespace bubbles
