// Output power (DPMS): swayidle blanks the screens after a while, through
// wlr-output-power-management (as wlopm does) or `bubblectl output power`, and lights them
// when the user is back. A blanked output keeps its place in the table: its panels stay
// open, its bubbles stay where they are, and output management still lists it as enabled,
// as in sway.
//
// The protocol is served here rather than by wlroots: wlroots reports an output's mode as
// whether it is enabled, and the headless and nested backends cannot disable one, so there
// an output is blanked by showing black (Output::set_power), which its mode must tell.
#pragma once

#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"

#include <list>
#include <memory>
#include <optional>
#include <string>

namespace bubbles {

class Output;
class Server;

// Turns the output named (or every output of the table, for "*") off or on; the one place
// both the protocol and the control protocol go through.
std::optional<std::string> set_output_power(Server& server, const std::string& name, bool on);

class OutputPower {
public:
    explicit OutputPower(Server& server);
    ~OutputPower();
    OutputPower(const OutputPower&) = delete;
    OutputPower& operator=(const OutputPower&) = delete;

    // Tells the client controlling the output its mode (after a change).
    void announce(const Output& output) const;

private:
    // One client's control of one output (the protocol gives each output to one at a time).
    struct Control {
        OutputPower* owner = nullptr;
        wl_resource* resource = nullptr;
        wlr_output* output = nullptr; // null once the output is gone: the control is inert
        Listener output_destroy;
    };
    static void bind(wl_client* client, void* data, uint32_t version, uint32_t id);
    static void get_output_power(wl_client* client, wl_resource* manager, uint32_t id,
                                 wl_resource* output);
    static void set_mode(wl_client* client, wl_resource* resource, uint32_t mode);
    static void control_destroyed(wl_resource* resource);
    void send_mode(const Control& control) const;

    Server& server_;
    wl_global* global_;
    std::list<std::unique_ptr<Control>> controls_;
};

} // namespace bubbles
