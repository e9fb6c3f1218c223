// The one way an operation document ({"op": ..., arguments}) is run: the control protocol
// (bubblectl, scripts) and the key bindings both come here with a document in memory, so a
// key does exactly what the same bubblectl command does and nothing is serialised between
// them. The document is checked against the operation schema first.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace bubbles {

class Server;

struct CommandResult {
    enum class Status {
        done,
        invalid_argument, // the document is not one the operation takes
        unknown_bubble,   // a bubble it names does not exist
        failed,           // the operation was tried and could not be done
    } status = Status::done;
    nlohmann::json answer; // done: the bubble's entry, or a document of the operation's own
    std::string error;     // otherwise: one line

    bool ok() const { return status == Status::done; }
};

CommandResult run_command(Server& server, const nlohmann::json& doc);

} // namespace bubbles
