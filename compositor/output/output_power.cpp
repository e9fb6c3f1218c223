#include "output_power.hpp"

#include "compositor/output/output.hpp"
#include "compositor/server.hpp"
#include "compositor/util/protocol_resource.hpp"
#include "wlr-output-power-management-unstable-v1-protocol.h"

namespace bubbles {

std::optional<std::string> set_output_power(Server& server, const std::string& name, bool on) {
    bool found = false;
    for (const auto& out : server.outputs) {
        if (name != "*" && name != out->wlr->name) continue;
        found = true;
        // All outputs means those in the table; one disabled outright is not touched.
        if (name == "*" && !out->wlr->enabled && !out->powered_off()) continue;
        if (on == !out->powered_off()) continue;
        if (!out->set_power(on))
            return std::string("output ") + out->wlr->name + " cannot be turned " +
                   (on ? "on" : "off");
        wlr_log(WLR_INFO, "output %s turned %s", out->wlr->name, on ? "on" : "off");
        if (server.output_power) server.output_power->announce(*out);
    }
    if (!found) return "there is no output '" + name + "'";
    return std::nullopt;
}

OutputPower::OutputPower(Server& server)
    : server_(server)
    , global_(wl_global_create(server.display, &zwlr_output_power_manager_v1_interface, 1, this,
                               &OutputPower::bind)) {}

OutputPower::~OutputPower() {
    for (const auto& c : controls_) wl_resource_set_user_data(c->resource, nullptr);
    controls_.clear();
    if (global_) wl_global_destroy(global_);
}

void OutputPower::bind(wl_client* client, void* data, uint32_t version, uint32_t id) {
    static const struct zwlr_output_power_manager_v1_interface manager_impl = {
        .get_output_power = &OutputPower::get_output_power,
        .destroy = destroy_resource,
    };
    make_resource(client, &zwlr_output_power_manager_v1_interface, int(version), id, &manager_impl,
                  data);
}

void OutputPower::get_output_power(wl_client* client, wl_resource* manager, uint32_t id,
                                   wl_resource* output_resource) {
    static const struct zwlr_output_power_v1_interface power_impl = {
        .set_mode = &OutputPower::set_mode,
        .destroy = destroy_resource,
    };
    auto* self = static_cast<OutputPower*>(wl_resource_get_user_data(manager));
    wl_resource* resource =
        make_resource(client, &zwlr_output_power_v1_interface, wl_resource_get_version(manager), id,
                      &power_impl, nullptr);
    if (!resource) return;
    wlr_output* output = wlr_output_from_resource(output_resource);
    bool taken = false;
    for (const auto& c : self->controls_) taken = taken || (output && c->output == output);
    if (!output || taken) {
        // An output that is gone, or one another client controls already.
        zwlr_output_power_v1_send_failed(resource);
        return;
    }
    auto control = std::make_unique<Control>();
    Control* c = control.get();
    c->owner = self;
    c->resource = resource;
    c->output = output;
    self->controls_.push_back(std::move(control));
    wl_resource_set_user_data(resource, c);
    wl_resource_set_destructor(resource, &OutputPower::control_destroyed);
    c->output_destroy.connect(&output->events.destroy, [c](void*) {
        zwlr_output_power_v1_send_failed(c->resource);
        c->output = nullptr;
        c->output_destroy.disconnect();
    });
    self->send_mode(*c);
}

void OutputPower::control_destroyed(wl_resource* resource) {
    const auto* gone = static_cast<Control*>(wl_resource_get_user_data(resource));
    if (!gone) return; // inert from the start, or the manager went first
    gone->owner->controls_.remove_if([gone](const auto& c) { return c.get() == gone; });
}

void OutputPower::set_mode(wl_client*, wl_resource* resource, uint32_t mode) {
    const auto* c = static_cast<Control*>(wl_resource_get_user_data(resource));
    if (mode != ZWLR_OUTPUT_POWER_V1_MODE_ON && mode != ZWLR_OUTPUT_POWER_V1_MODE_OFF) {
        wl_resource_post_error(resource, ZWLR_OUTPUT_POWER_V1_ERROR_INVALID_MODE,
                               "power mode %u is neither on nor off", mode);
        return;
    }
    if (!c || !c->output) return; // inert: it has been told it failed
    // The protocol has no way to say no: a refusal is logged, and the client is told the
    // mode the output keeps.
    if (auto error = set_output_power(c->owner->server_, c->output->name,
                                      mode == ZWLR_OUTPUT_POWER_V1_MODE_ON)) {
        wlr_log(WLR_ERROR, "output power: %s", error->c_str());
        c->owner->send_mode(*c);
    }
}

void OutputPower::announce(const Output& output) const {
    for (const auto& c : controls_)
        if (c->output == output.wlr) send_mode(*c);
}

void OutputPower::send_mode(const Control& control) const {
    for (const auto& out : server_.outputs)
        if (out->wlr == control.output)
            zwlr_output_power_v1_send_mode(control.resource, out->powered_off()
                                                                 ? ZWLR_OUTPUT_POWER_V1_MODE_OFF
                                                                 : ZWLR_OUTPUT_POWER_V1_MODE_ON);
}

} // namespace bubbles
