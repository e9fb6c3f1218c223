// What every protocol object bubbles serves by hand (output power, the session lock) does
// first: make the resource with its implementation, or tell the client it is out of memory.
#pragma once

#include "compositor/wlr.hpp"

namespace bubbles {

// The resource of the interface at the version, implemented; null (the client told) when it
// cannot be made.
inline wl_resource* make_resource(wl_client* client, const wl_interface* interface, int version,
                                  uint32_t id, const void* implementation, void* data,
                                  wl_resource_destroy_func_t destroyed = nullptr) {
    wl_resource* resource = wl_resource_create(client, interface, version, id);
    if (!resource) {
        wl_client_post_no_memory(client);
        return nullptr;
    }
    wl_resource_set_implementation(resource, implementation, data, destroyed);
    return resource;
}

// The destroy request of most interfaces.
inline void destroy_resource(wl_client*, wl_resource* resource) {
    wl_resource_destroy(resource);
}

} // namespace bubbles
