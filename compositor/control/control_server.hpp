// The server side of bubbles-control-unstable-v1: queries and operations for bubblectl,
// scripts and tests. Answers are JSON; failures are events, never disconnects.
#pragma once

#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace bubbles {

class Server;
class Bubble;

class ControlServer {
public:
    explicit ControlServer(Server& server);
    ~ControlServer();

    // The JSON documents the requests answer with (also used by the tests of this module).
    std::string list_json() const;
    // Null (the JSON literal) when the point is off the bubble; an error message when the
    // bubble does not exist.
    bool map_json(uint32_t id, double x, double y, std::string& out) const;
    // The other direction: a surface-local point to the table.
    bool map_surface_json(uint32_t id, double x, double y, std::string& out) const;
    std::string stats_json() const;
    // Runs an operation document ({"op": ..., arguments}) as the protocol's run request
    // does (control/commands); true with the answer in out, or false with a one-line error
    // in out and the protocol's error code.
    bool run_json(const std::string& request, std::string& out, uint32_t& code);
    void repaint(unsigned frames);

private:
    static void bind(wl_client* client, void* data, uint32_t version, uint32_t id);
    Server& server_;
    wl_global* global_;
};

} // namespace bubbles
