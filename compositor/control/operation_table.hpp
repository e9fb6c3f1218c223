// The control protocol's operations by name: each reads its arguments from the document
// and runs the one Operations call that does the work (shared with the laser UI and the
// menus), so that run_json only dispatches and answers.
#pragma once

#include "op_args.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace bubbles {

class Server;
class ControlServer;

// One operation document being run, and what its handler leaves for the answer.
struct OpCall {
    const nlohmann::json& doc;
    OpArgs args;
    Server& server;
    const ControlServer& control;

    OpError error;                      // the operation refused (or an argument was bad)
    uint32_t id = 0;                    // the bubble whose JSON answers
    std::optional<std::string> answer;  // a document of its own instead
    std::optional<std::string> refused; // refused before anything ran
    bool unknown_bubble = false;        // refused for want of the bubble

    // Runs the operation, unless an argument was bad.
    template <class Operation> void run(Operation&& operation) {
        if (!args.error().empty()) {
            error = args.error();
            return;
        }
        error = operation();
    }
};

using OpHandler = void (*)(OpCall&);

// The handler of the named operation; null for an unknown one.
OpHandler find_operation(std::string_view name);

} // namespace bubbles
