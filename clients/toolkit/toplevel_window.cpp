#include "clients/toolkit/toplevel_window.hpp"

#include "xdg-shell-client-protocol.h"

#include <wayland-client.h>
#include <xkbcommon/xkbcommon.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>
#include <utility>

namespace bubbles::client {

namespace {

ToplevelWindow& self(void* data) {
    return *static_cast<ToplevelWindow*>(data);
}

const wl_registry_listener registry_listener = {
    .global = [](void* data, wl_registry* r, uint32_t name, const char* interface,
                 uint32_t version) { self(data).on_global(r, name, interface, version); },
    .global_remove = [](void*, wl_registry*, uint32_t) {},
};

const xdg_wm_base_listener wm_base_listener = {
    .ping = [](void*, xdg_wm_base* base, uint32_t serial) { xdg_wm_base_pong(base, serial); },
};

const xdg_surface_listener xdg_surface_listener_ = {
    .configure = [](void* data, xdg_surface*,
                    uint32_t serial) { self(data).on_surface_configure(serial); },
};

const xdg_toplevel_listener toplevel_listener = {
    .configure = [](void* data, xdg_toplevel*, int32_t w, int32_t h,
                    wl_array*) { self(data).on_configure(w, h); },
    .close = [](void* data, xdg_toplevel*) { self(data).events.close_requested(); },
    .configure_bounds = [](void*, xdg_toplevel*, int32_t, int32_t) {},
    .wm_capabilities = [](void*, xdg_toplevel*, wl_array*) {},
};

const wl_pointer_listener pointer_listener = {
    .enter =
        [](void* data, wl_pointer*, uint32_t serial, wl_surface*, wl_fixed_t x, wl_fixed_t y) {
            self(data).note_serial(serial);
            self(data).events.pointer_motion(wl_fixed_to_double(x), wl_fixed_to_double(y));
        },
    .leave = [](void*, wl_pointer*, uint32_t, wl_surface*) {},
    .motion =
        [](void* data, wl_pointer*, uint32_t, wl_fixed_t x, wl_fixed_t y) {
            self(data).events.pointer_motion(wl_fixed_to_double(x), wl_fixed_to_double(y));
        },
    .button =
        [](void* data, wl_pointer*, uint32_t serial, uint32_t, uint32_t button, uint32_t state) {
            self(data).note_serial(serial);
            self(data).events.pointer_button(button, state == WL_POINTER_BUTTON_STATE_PRESSED);
        },
    .axis =
        [](void* data, wl_pointer*, uint32_t, uint32_t axis, wl_fixed_t value) {
            self(data).events.pointer_axis(axis, wl_fixed_to_double(value));
        },
    .frame = [](void*, wl_pointer*) {},
    .axis_source = [](void*, wl_pointer*, uint32_t) {},
    .axis_stop = [](void*, wl_pointer*, uint32_t, uint32_t) {},
    .axis_discrete = [](void*, wl_pointer*, uint32_t, int32_t) {},
    .axis_value120 = [](void*, wl_pointer*, uint32_t, int32_t) {},
};

const wl_keyboard_listener keyboard_listener = {
    .keymap =
        [](void* data, wl_keyboard*, uint32_t format, int32_t fd, uint32_t size) {
            if (format == WL_KEYBOARD_KEYMAP_FORMAT_XKB_V1) self(data).on_keymap(fd, size);
            close(fd);
        },
    .enter = [](void* data, wl_keyboard*, uint32_t serial, wl_surface*,
                wl_array*) { self(data).note_serial(serial); },
    .leave = [](void*, wl_keyboard*, uint32_t, wl_surface*) {},
    .key =
        [](void* data, wl_keyboard*, uint32_t serial, uint32_t, uint32_t key, uint32_t state) {
            self(data).note_serial(serial);
            self(data).on_key(key, state == WL_KEYBOARD_KEY_STATE_PRESSED);
        },
    .modifiers = [](void* data, wl_keyboard*, uint32_t, uint32_t depressed, uint32_t latched,
                    uint32_t locked,
                    uint32_t group) { self(data).on_modifiers(depressed, latched, locked, group); },
    .repeat_info = [](void*, wl_keyboard*, int32_t, int32_t) {},
};

const wl_seat_listener seat_listener = {
    .capabilities = [](void* data, wl_seat*,
                       uint32_t caps) { self(data).on_seat_capabilities(caps); },
    .name = [](void*, wl_seat*, const char*) {},
};

const wl_callback_listener frame_listener = {
    .done = [](void* data, wl_callback*, uint32_t ms) { self(data).on_frame_done(ms); },
};

} // namespace

ToplevelWindow::ToplevelWindow(const std::string& app_id, const std::string& title,
                               WindowEvents& handlers)
    : events(handlers) {
    display_ = wl_display_connect(nullptr);
    if (!display_) throw std::runtime_error("cannot connect to the Wayland compositor");
    xkb_ = xkb_context_new(XKB_CONTEXT_NO_FLAGS);
    registry_ = wl_display_get_registry(display_);
    wl_registry_add_listener(registry_, &registry_listener, this);
    wl_display_roundtrip(display_);
    if (!compositor_ || !shm_ || !wm_base_)
        throw std::runtime_error("the compositor lacks wl_compositor, wl_shm or xdg_wm_base");
    wl_display_roundtrip(display_); // the seat's capabilities
    if (seat_ && data_device_manager_)
        clipboard_ = std::make_unique<Clipboard>(
            data_device_manager_, seat_,
            [this](const std::string& text) { events.selection(text); });
    surface_ = wl_compositor_create_surface(compositor_);
    xdg_surface_ = xdg_wm_base_get_xdg_surface(wm_base_, surface_);
    xdg_surface_add_listener(xdg_surface_, &xdg_surface_listener_, this);
    toplevel_ = xdg_surface_get_toplevel(xdg_surface_);
    xdg_toplevel_add_listener(toplevel_, &toplevel_listener, this);
    xdg_toplevel_set_app_id(toplevel_, app_id.c_str());
    xdg_toplevel_set_title(toplevel_, title.c_str());
    wl_surface_commit(surface_);
    while (!configured_ && wl_display_dispatch(display_) >= 0) {
    }
    if (!configured_) throw std::runtime_error("the compositor closed the connection");
}

ToplevelWindow::~ToplevelWindow() {
    buffers_.clear();
    clipboard_.reset();
    if (data_device_manager_) wl_data_device_manager_destroy(data_device_manager_);
    if (frame_callback_) wl_callback_destroy(frame_callback_);
    if (toplevel_) xdg_toplevel_destroy(toplevel_);
    if (xdg_surface_) xdg_surface_destroy(xdg_surface_);
    if (surface_) wl_surface_destroy(surface_);
    if (pointer_) wl_pointer_release(pointer_);
    if (keyboard_) wl_keyboard_release(keyboard_);
    if (xkb_state_) xkb_state_unref(xkb_state_);
    if (keymap_) xkb_keymap_unref(keymap_);
    if (xkb_) xkb_context_unref(xkb_);
    if (seat_) wl_seat_release(seat_);
    if (wm_base_) xdg_wm_base_destroy(wm_base_);
    if (shm_) wl_shm_destroy(shm_);
    if (compositor_) wl_compositor_destroy(compositor_);
    if (registry_) wl_registry_destroy(registry_);
    if (display_) wl_display_disconnect(display_);
}

void ToplevelWindow::on_global(wl_registry* r, uint32_t name, const char* interface,
                               uint32_t version) {
    const auto bind = [&](const wl_interface* which, uint32_t want) {
        return wl_registry_bind(r, name, which, version < want ? version : want);
    };
    if (std::strcmp(interface, wl_compositor_interface.name) == 0 && !compositor_) {
        compositor_ = static_cast<wl_compositor*>(bind(&wl_compositor_interface, 4));
    } else if (std::strcmp(interface, wl_shm_interface.name) == 0 && !shm_) {
        shm_ = static_cast<wl_shm*>(bind(&wl_shm_interface, 1));
    } else if (std::strcmp(interface, xdg_wm_base_interface.name) == 0 && !wm_base_) {
        wm_base_ = static_cast<xdg_wm_base*>(bind(&xdg_wm_base_interface, 1));
        xdg_wm_base_add_listener(wm_base_, &wm_base_listener, this);
    } else if (std::strcmp(interface, wl_seat_interface.name) == 0 && !seat_) {
        seat_ = static_cast<wl_seat*>(bind(&wl_seat_interface, 5));
        wl_seat_add_listener(seat_, &seat_listener, this);
    } else if (std::strcmp(interface, wl_data_device_manager_interface.name) == 0 &&
               !data_device_manager_) {
        data_device_manager_ =
            static_cast<wl_data_device_manager*>(bind(&wl_data_device_manager_interface, 3));
    }
}

void ToplevelWindow::on_configure(int width, int height) {
    pending_width_ = width;
    pending_height_ = height;
}

void ToplevelWindow::on_surface_configure(uint32_t serial) {
    xdg_surface_ack_configure(xdg_surface_, serial);
    configured_ = true;
    events.configured(pending_width_, pending_height_);
}

void ToplevelWindow::on_seat_capabilities(uint32_t caps) {
    const bool has_pointer = caps & WL_SEAT_CAPABILITY_POINTER;
    const bool has_keyboard = caps & WL_SEAT_CAPABILITY_KEYBOARD;
    if (has_pointer && !pointer_) {
        pointer_ = wl_seat_get_pointer(seat_);
        wl_pointer_add_listener(pointer_, &pointer_listener, this);
    } else if (!has_pointer && pointer_) {
        wl_pointer_release(pointer_);
        pointer_ = nullptr;
    }
    if (has_keyboard && !keyboard_) {
        keyboard_ = wl_seat_get_keyboard(seat_);
        wl_keyboard_add_listener(keyboard_, &keyboard_listener, this);
    } else if (!has_keyboard && keyboard_) {
        wl_keyboard_release(keyboard_);
        keyboard_ = nullptr;
    }
}

void ToplevelWindow::on_keymap(int fd, uint32_t size) {
    void* map = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (map == MAP_FAILED) return;
    xkb_keymap* keymap = xkb_keymap_new_from_buffer(
        xkb_, static_cast<const char*>(map), strnlen(static_cast<const char*>(map), size),
        XKB_KEYMAP_FORMAT_TEXT_V1, XKB_KEYMAP_COMPILE_NO_FLAGS);
    munmap(map, size);
    if (!keymap) return;
    if (xkb_state_) xkb_state_unref(xkb_state_);
    if (keymap_) xkb_keymap_unref(keymap_);
    keymap_ = keymap;
    xkb_state_ = xkb_state_new(keymap_);
    // An evdev keymap names its keys by their place (AC01 is the key right of Caps Lock, at
    // evdev code 30); keymaps that tools upload for typing text number their keys arbitrarily.
    const char* name = xkb_keymap_key_get_name(keymap_, 30 + 8);
    physical_keymap_ = name && std::strcmp(name, "AC01") == 0;
}

void ToplevelWindow::on_key(uint32_t key, bool pressed) {
    if (!xkb_state_) return;
    const xkb_keysym_t sym = xkb_state_key_get_one_sym(xkb_state_, key + 8);
    events.key(key, sym, pressed, physical_keymap_);
}

void ToplevelWindow::on_modifiers(uint32_t depressed, uint32_t latched, uint32_t locked,
                                  uint32_t group) {
    if (xkb_state_) xkb_state_update_mask(xkb_state_, depressed, latched, locked, 0, 0, group);
}

void ToplevelWindow::on_frame_done(uint32_t ms) {
    if (frame_callback_) wl_callback_destroy(frame_callback_);
    frame_callback_ = nullptr;
    if (auto shown = std::exchange(shown_, {})) {
        // The callback's time is CLOCK_MONOTONIC milliseconds cut to 32 bits: widened by
        // the clock now.
        timespec t{};
        clock_gettime(CLOCK_MONOTONIC, &t);
        const uint64_t now_ms = uint64_t(t.tv_sec) * 1000 + uint64_t(t.tv_nsec) / 1000000;
        shown((now_ms - uint32_t(uint32_t(now_ms) - ms)) * 1000000ull);
    }
    events.frame_done();
}

void ToplevelWindow::set_selection(const std::string& text) {
    if (clipboard_ && last_serial_) clipboard_->set(text, last_serial_);
}

void ToplevelWindow::set_title(const std::string& title) {
    xdg_toplevel_set_title(toplevel_, title.c_str());
}

void ToplevelWindow::set_fixed_size(int width, int height) {
    xdg_toplevel_set_min_size(toplevel_, width, height);
    xdg_toplevel_set_max_size(toplevel_, width, height);
}

ShmBuffer* ToplevelWindow::free_buffer(int width, int height) {
    // Buffers of an old size go as soon as the compositor lets them go.
    std::erase_if(buffers_, [&](const auto& b) {
        return !b->busy && (b->width() != width || b->height() != height);
    });
    for (auto& b : buffers_)
        if (!b->busy && b->width() == width && b->height() == height) return b.get();
    if (buffers_.size() >= 3) return nullptr;
    buffers_.push_back(std::make_unique<ShmBuffer>(shm_, width, height));
    return buffers_.back().get();
}

void ToplevelWindow::present(ShmBuffer& buffer, std::span<const Rect> damage,
                             std::function<void(uint64_t)> shown) {
    wl_surface_attach(surface_, buffer.buffer(), 0, 0);
    if (damage.empty()) wl_surface_damage_buffer(surface_, 0, 0, buffer.width(), buffer.height());
    for (const Rect& r : damage) wl_surface_damage_buffer(surface_, r.x, r.y, r.width, r.height);
    if (!frame_callback_) {
        frame_callback_ = wl_surface_frame(surface_);
        wl_callback_add_listener(frame_callback_, &frame_listener, this);
    }
    if (shown) shown_ = std::move(shown);
    buffer.busy = true;
    wl_surface_commit(surface_);
}

bool ToplevelWindow::wait(std::span<pollfd> extra, int timeout_ms) {
    while (wl_display_prepare_read(display_) != 0) wl_display_dispatch_pending(display_);
    if (wl_display_flush(display_) < 0 && errno != EAGAIN) {
        wl_display_cancel_read(display_);
        return false;
    }
    std::vector<pollfd> fds;
    fds.push_back({wl_display_get_fd(display_), POLLIN, 0});
    for (const pollfd& p : extra) fds.push_back({p.fd, p.events, 0});
    const int clipboard_fd = clipboard_ ? clipboard_->reading_fd() : -1;
    if (clipboard_fd >= 0) fds.push_back({clipboard_fd, POLLIN, 0});
    const int n = poll(fds.data(), fds.size(), timeout_ms);
    if (n > 0 && (fds[0].revents & POLLIN)) {
        if (wl_display_read_events(display_) < 0) return false;
    } else {
        wl_display_cancel_read(display_);
        if (fds[0].revents & (POLLERR | POLLHUP)) return false;
    }
    for (size_t i = 0; i < extra.size(); ++i) extra[i].revents = fds[i + 1].revents;
    if (clipboard_fd >= 0 && fds.back().revents) clipboard_->read_some();
    return wl_display_dispatch_pending(display_) >= 0;
}

} // namespace bubbles::client
