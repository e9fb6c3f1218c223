#include "commands.hpp"

#include "bubble_report.hpp"
#include "operation_schema.hpp"
#include "operation_table.hpp"

#include "compositor/server.hpp"

namespace bubbles {

namespace {

using nlohmann::json;

// The keys an operation takes, for a message about one it does not.
std::string keys_of(const OperationSpec& op) {
    std::string out;
    for (const auto& a : op.positional) out += (out.empty() ? "" : ", ") + std::string(a.key);
    for (const char* n : op.named) out += (out.empty() ? "" : ", ") + std::string(n);
    return out.empty() ? "nothing" : out;
}

CommandResult refuse(CommandResult::Status status, std::string error) {
    CommandResult r;
    r.status = status;
    r.error = std::move(error);
    return r;
}

} // namespace

CommandResult run_command(Server& server, const json& doc) {
    using Status = CommandResult::Status;
    if (!doc.is_object() || !doc.contains("op") || !doc["op"].is_string())
        return refuse(Status::invalid_argument, "an operation is a JSON object with an \"op\"");
    const std::string name = doc["op"].get<std::string>();
    const OperationSpec* spec = find_operation_spec(name);
    const OpHandler handler = find_operation(name);
    if (!spec || !handler)
        return refuse(Status::invalid_argument, "unknown operation '" + name + "'");
    // A key the operation does not take is a mistake of the caller's (a misspelt argument
    // would otherwise be ignored and its default used).
    for (const auto& [key, value] : doc.items())
        if (key != "op" && !spec->takes(key))
            return refuse(Status::invalid_argument, "'" + name + "' takes no '" + key +
                                                        "' (it takes " + keys_of(*spec) + ")");
    if (std::string e = check_choices(*spec, doc); !e.empty())
        return refuse(Status::invalid_argument, e);
    OpCall call(doc, server);
    handler(call);
    if (call.refused || call.error) {
        const bool unknown =
            call.unknown_bubble || (call.error && call.error->rfind("no bubble", 0) == 0);
        const bool bad = call.refused || call.bad_argument;
        return refuse(unknown ? Status::unknown_bubble
                      : bad   ? Status::invalid_argument
                              : Status::failed,
                      call.refused ? *call.refused : *call.error);
    }
    CommandResult r;
    if (call.answer) {
        r.answer = std::move(*call.answer);
    } else {
        const Bubble* b = server.find_bubble(call.id);
        r.answer = b ? bubble_json(server, *b) : json(nullptr);
    }
    return r;
}

} // namespace bubbles
