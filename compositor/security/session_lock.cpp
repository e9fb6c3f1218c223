#include "session_lock.hpp"

#include "compositor/input/seat.hpp"
#include "compositor/output/output.hpp"
#include "compositor/server.hpp"
#include "compositor/util/protocol_resource.hpp"
#include "ext-session-lock-v1-protocol.h"

namespace bubbles {

// One locker's lock: its surfaces, one per output.
struct SessionLock::Lock {
    SessionLock* owner = nullptr;
    wl_resource* resource = nullptr;
    bool sent_locked = false;
    std::list<std::unique_ptr<LockSurface>> surfaces;
};

struct SessionLock::LockSurface {
    Lock* lock = nullptr;
    wl_resource* resource = nullptr;
    wlr_surface* surface = nullptr;
    wlr_output* output = nullptr; // null once the output is gone
    uint32_t configure_serial = 0;
    bool mapped = false; // committed with a buffer
    Listener surface_destroy, output_destroy;
};

SessionLock::SessionLock(Server& server)
    : server_(server)
    , global_(wl_global_create(server.display, &ext_session_lock_manager_v1_interface, 1, this,
                               &SessionLock::bind)) {}

const wlr_surface_role SessionLock::role_ = {
    .name = "ext_session_lock_surface_v1",
    .commit = &SessionLock::role_commit,
    .precommit = nullptr,
};

SessionLock::~SessionLock() {
    for (const auto& lock : locks_) {
        wl_resource_set_user_data(lock->resource, nullptr);
        for (const auto& s : lock->surfaces) {
            wl_resource_set_user_data(s->resource, nullptr);
            if (s->surface) s->surface->role_data = nullptr;
        }
    }
    locks_.clear();
    if (global_) wl_global_destroy(global_);
}

void SessionLock::bind(wl_client* client, void* data, uint32_t version, uint32_t id) {
    static const struct ext_session_lock_manager_v1_interface manager_impl = {
        .destroy = destroy_resource,
        .lock = &SessionLock::lock_request,
    };
    make_resource(client, &ext_session_lock_manager_v1_interface, int(version), id, &manager_impl,
                  data);
}

void SessionLock::lock_request(wl_client* client, wl_resource* manager, uint32_t id) {
    static const struct ext_session_lock_v1_interface lock_impl = {
        .destroy = &SessionLock::destroy_lock,
        .get_lock_surface = &SessionLock::get_lock_surface,
        .unlock_and_destroy = &SessionLock::unlock_and_destroy,
    };
    auto* self = static_cast<SessionLock*>(wl_resource_get_user_data(manager));
    auto lock = std::make_unique<Lock>();
    wl_resource* resource =
        make_resource(client, &ext_session_lock_v1_interface, wl_resource_get_version(manager), id,
                      &lock_impl, lock.get(), &SessionLock::lock_resource_gone);
    if (!resource) return;
    lock->owner = self;
    lock->resource = resource;
    Lock* l = lock.get();
    self->locks_.push_back(std::move(lock));
    if (self->current_) {
        // One locker at a time: another one's live lock is not taken over.
        wlr_log(WLR_INFO, "session lock: refused, another locker holds the lock");
        ext_session_lock_v1_send_finished(resource);
        return;
    }
    // Locked at once, before the answer: nothing of the session shows in the next frame.
    self->current_ = l;
    l->sent_locked = true;
    self->set_locked(true);
    ext_session_lock_v1_send_locked(resource);
}

void SessionLock::get_lock_surface(wl_client* client, wl_resource* lock_resource, uint32_t id,
                                   wl_resource* surface_resource, wl_resource* output_resource) {
    static const struct ext_session_lock_surface_v1_interface surface_impl = {
        .destroy = destroy_resource,
        .ack_configure = &SessionLock::ack_configure,
    };
    auto* lock = static_cast<Lock*>(wl_resource_get_user_data(lock_resource));
    wlr_surface* surface = wlr_surface_from_resource(surface_resource);
    wlr_output* output = wlr_output_from_resource(output_resource);
    wl_resource* resource = make_resource(client, &ext_session_lock_surface_v1_interface,
                                          wl_resource_get_version(lock_resource), id, &surface_impl,
                                          nullptr, &SessionLock::surface_resource_gone);
    if (!resource) return;
    if (!lock) return; // the compositor is going: the surface is inert
    for (const auto& s : lock->surfaces)
        if (output && s->output == output) {
            wl_resource_post_error(lock_resource, EXT_SESSION_LOCK_V1_ERROR_DUPLICATE_OUTPUT,
                                   "a lock surface for this output exists already");
            return;
        }
    auto ls = std::make_unique<LockSurface>();
    LockSurface* s = ls.get();
    if (!wlr_surface_set_role(surface, &role_, s, lock_resource, EXT_SESSION_LOCK_V1_ERROR_ROLE))
        return;
    s->lock = lock;
    s->resource = resource;
    s->surface = surface;
    s->output = output;
    wl_resource_set_user_data(resource, s);
    s->surface_destroy.connect(&surface->events.destroy, [s](void*) {
        Lock* l = s->lock;
        SessionLock* owner = l->owner;
        wl_resource_set_user_data(s->resource, nullptr);
        l->surfaces.remove_if([s](const auto& x) { return x.get() == s; });
        owner->surfaces_changed();
    });
    if (output)
        s->output_destroy.connect(&output->events.destroy, [s](void*) {
            s->output = nullptr;
            s->output_destroy.disconnect();
        });
    lock->surfaces.push_back(std::move(ls));
    // Its size is the output's, in surface-local (logical) pixels, exactly.
    int width = 0, height = 0;
    if (output) wlr_output_effective_resolution(output, &width, &height);
    s->configure_serial = wl_display_next_serial(lock->owner->server_.display);
    ext_session_lock_surface_v1_send_configure(
        resource, s->configure_serial, static_cast<uint32_t>(width), static_cast<uint32_t>(height));
}

void SessionLock::ack_configure(wl_client*, wl_resource* resource, uint32_t serial) {
    auto* s = static_cast<LockSurface*>(wl_resource_get_user_data(resource));
    if (s && serial != s->configure_serial)
        wl_resource_post_error(resource, EXT_SESSION_LOCK_SURFACE_V1_ERROR_INVALID_SERIAL,
                               "ack_configure with a serial that was not sent");
}

void SessionLock::surface_resource_gone(wl_resource* resource) {
    auto* s = static_cast<LockSurface*>(wl_resource_get_user_data(resource));
    if (!s) return;
    // The surface keeps its role but is shown no more: its output falls back to the colour.
    s->surface->role_data = nullptr;
    Lock* l = s->lock;
    SessionLock* owner = l->owner;
    l->surfaces.remove_if([s](const auto& x) { return x.get() == s; });
    owner->surfaces_changed();
}

void SessionLock::role_commit(wlr_surface* surface) {
    auto* s = static_cast<LockSurface*>(surface->role_data);
    if (!s) return;
    const bool was = s->mapped;
    s->mapped = wlr_surface_has_buffer(surface);
    SessionLock* owner = s->lock->owner;
    if (s->output)
        for (const auto& out : owner->server_.outputs)
            if (out->wlr == s->output) out->damage_whole();
    if (was != s->mapped) owner->surfaces_changed();
}

void SessionLock::unlock_and_destroy(wl_client*, wl_resource* resource) {
    auto* lock = static_cast<Lock*>(wl_resource_get_user_data(resource));
    if (lock && !lock->sent_locked) {
        wl_resource_post_error(resource, EXT_SESSION_LOCK_V1_ERROR_INVALID_UNLOCK,
                               "unlock_and_destroy on a lock that was never locked");
        return;
    }
    if (lock && lock == lock->owner->current_) {
        lock->owner->current_ = nullptr;
        lock->owner->set_locked(false);
        wlr_log(WLR_INFO, "session lock: unlocked by the locker");
    }
    wl_resource_destroy(resource);
}

void SessionLock::destroy_lock(wl_client*, wl_resource* resource) {
    auto* lock = static_cast<Lock*>(wl_resource_get_user_data(resource));
    if (lock && lock->sent_locked) {
        // Only unlock_and_destroy ends a lock that took: the session stays locked.
        wl_resource_post_error(resource, EXT_SESSION_LOCK_V1_ERROR_INVALID_DESTROY,
                               "a lock that was locked ends with unlock_and_destroy");
        return;
    }
    wl_resource_destroy(resource);
}

void SessionLock::lock_resource_gone(wl_resource* resource) {
    auto* lock = static_cast<Lock*>(wl_resource_get_user_data(resource));
    if (!lock) return;
    SessionLock* self = lock->owner;
    if (self->current_ == lock) {
        // The locker went without unlocking: the session stays locked, in the solid colour.
        self->current_ = nullptr;
        wlr_log(WLR_ERROR, "session lock: the locker went without unlocking; the session "
                           "stays locked until a new locker unlocks it");
    }
    for (const auto& s : lock->surfaces) {
        wl_resource_set_user_data(s->resource, nullptr);
        s->surface->role_data = nullptr;
    }
    self->locks_.remove_if([lock](const auto& l) { return l.get() == lock; });
    if (self->locked_) self->surfaces_changed();
}

void SessionLock::set_locked(bool locked) {
    locked_ = locked;
    server_.damage_whole();
    server_.seat->lock_changed();
}

void SessionLock::surfaces_changed() {
    if (!locked_) return;
    server_.damage_whole();
    server_.seat->lock_changed();
}

SessionLock::LockSurface* SessionLock::lock_surface_of(const wlr_surface* surface) const {
    if (!current_ || !surface) return nullptr;
    for (const auto& s : current_->surfaces)
        if (s->surface == surface) return s.get();
    return nullptr;
}

wlr_surface* SessionLock::surface_on(const wlr_output* output) const {
    if (!locked_ || !current_) return nullptr;
    for (const auto& s : current_->surfaces)
        if (s->output == output && s->mapped) return s->surface;
    return nullptr;
}

wlr_surface* SessionLock::any_surface() const {
    if (!locked_ || !current_) return nullptr;
    for (const auto& s : current_->surfaces)
        if (s->output && s->mapped) return s->surface;
    return nullptr;
}

bool SessionLock::allows(const wlr_surface* surface) const {
    if (!surface) return false;
    const wlr_surface* root = wlr_surface_get_root_surface(const_cast<wlr_surface*>(surface));
    return lock_surface_of(root) != nullptr;
}

wlr_surface* SessionLock::surface_at(const warp::Vec2& table, double& sx, double& sy) const {
    if (!current_) return nullptr;
    for (const auto& s : current_->surfaces) {
        if (!s->mapped || !s->output) continue;
        const wlr_box* box = wlr_output_layout_get_box(server_.output_layout, s->output);
        if (!box || table.x() < box->x || table.y() < box->y || table.x() >= box->x + box->width ||
            table.y() >= box->y + box->height)
            continue;
        return wlr_surface_surface_at(s->surface, table.x() - box->x, table.y() - box->y, &sx, &sy);
    }
    return nullptr;
}

void SessionLock::frame_done(const Output& output, const timespec& when) const {
    if (wlr_surface* s = surface_on(output.wlr))
        wlr_surface_for_each_surface(
            s,
            [](wlr_surface* surface, int, int, void* data) {
                wlr_surface_send_frame_done(surface, static_cast<const timespec*>(data));
            },
            const_cast<timespec*>(&when));
}

size_t SessionLock::surfaces() const {
    return current_ ? current_->surfaces.size() : 0;
}

} // namespace bubbles
