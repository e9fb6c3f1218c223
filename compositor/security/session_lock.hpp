// ext-session-lock-v1, served by bubbles (wlroots 0.15 has none). A locker (swaylock 1.7 and
// later) asks to lock; the session is locked at once: every output shows the locker's
// surface for it, or a solid colour where it has none, and input reaches the locker's
// surfaces alone. Only the locker's unlock_and_destroy unlocks. A locker that dies, or
// drops its lock, leaves the session locked (the lock is abandoned) until a new locker locks
// and unlocks it: the lock is as strong as the compositor, not as the locker, which
// wlr-input-inhibitor could not promise.
#pragma once

#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

#include <cstdint>
#include <list>
#include <memory>

namespace bubbles {

class Server;
class Output;

class SessionLock {
public:
    explicit SessionLock(Server& server);
    ~SessionLock();
    SessionLock(const SessionLock&) = delete;
    SessionLock& operator=(const SessionLock&) = delete;

    // Locked: by a live locker, or abandoned by one that went.
    bool locked() const { return locked_; }
    bool abandoned() const { return locked_ && !current_; }
    // The locker's surface shown on the output (mapped, with a buffer), or null.
    wlr_surface* surface_on(const wlr_output* output) const;
    // One of the locker's surfaces shown on some output, or null.
    wlr_surface* any_surface() const;
    // Whether input may reach the surface while locked: one of the live locker's surfaces.
    bool allows(const wlr_surface* surface) const;
    // The locker's surface at a table point and the point in it, or null.
    wlr_surface* surface_at(const warp::Vec2& table, double& sx, double& sy) const;
    // Lock surfaces are the only ones drawn while locked: they get the frame callbacks.
    void frame_done(const Output& output, const timespec& when) const;
    size_t surfaces() const;

private:
    struct Lock;
    struct LockSurface;
    static void bind(wl_client* client, void* data, uint32_t version, uint32_t id);
    static void lock_request(wl_client* client, wl_resource* manager, uint32_t id);
    static void get_lock_surface(wl_client* client, wl_resource* lock, uint32_t id,
                                 wl_resource* surface, wl_resource* output);
    static void unlock_and_destroy(wl_client* client, wl_resource* lock);
    static void destroy_lock(wl_client* client, wl_resource* lock);
    static void lock_resource_gone(wl_resource* resource);
    static void ack_configure(wl_client* client, wl_resource* surface, uint32_t serial);
    static void surface_resource_gone(wl_resource* resource);
    // The role of lock surfaces: every commit of one lands in role_commit.
    static const wlr_surface_role role_;
    static void role_commit(wlr_surface* surface);
    // The locker's surface commits or goes: its output is drawn again, and the keyboard
    // goes to a lock surface that can take it.
    void surfaces_changed();
    void set_locked(bool locked);
    LockSurface* lock_surface_of(const wlr_surface* surface) const;

    Server& server_;
    wl_global* global_;
    bool locked_ = false;
    Lock* current_ = nullptr; // the live locker's lock
    std::list<std::unique_ptr<Lock>> locks_;
};

} // namespace bubbles
