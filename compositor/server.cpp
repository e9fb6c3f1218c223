#include "server.hpp"

#include "layout/table_layout.hpp"
#include "sensing/sensing_feed.hpp"

#include "bubble/light.hpp"
#include "control/control_server.hpp"
#include "input/idle_inhibitors.hpp"
#include "input/input_method_relay.hpp"
#include "input/laser_pointers.hpp"
#include "input/seat.hpp"
#include "input/tablet_script.hpp"
#include "input/touch_script.hpp"
#include "input/touchpad_script.hpp"
#include "interact/interaction.hpp"
#include "output/output.hpp"
#include "output/output_power.hpp"
#include "security/privileged_globals.hpp"
#include "security/session_lock.hpp"
#include "shell/layer_shell.hpp"
#include "shell/xdg_shell.hpp"
#include "shell/xwayland_shell.hpp"
#include "util/spawn.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <unistd.h>

namespace bubbles {

namespace {
// How soon a save that failed is tried again: room comes back when someone frees it.
} // namespace

Server::Server(Config cfg)
    : config(std::move(cfg)) {
    table_.add_observer(table_events_);
    display = wl_display_create();
    loop = wl_display_get_event_loop(display);
}

Server::~Server() {
    if (!display) return;
    // Clients go first, so that their resources are released while the globals exist.
    wl_display_destroy_clients(display);
    privileged.reset();
    session_lock.reset();
    layout_keeper_.stop();
    sensing.reset();
    lasers.reset();
    interaction.reset();
    table_layout.reset();
    control.reset();
    xwayland.reset();
    layer_shell.reset();
    xdg_shell.reset();
    table_.remove_observer(table_events_);
    table_.clear();
    // The scripted devices go while the seat that holds them is there.
    touch_script.reset();
    tablet_script.reset();
    touchpad_script.reset();
    seat.reset();
    output_power.reset();
    outputs.clear();
    new_output_.disconnect();
    layout_change_.disconnect();
    output_apply_.disconnect();
    output_test_.disconnect();
    xdg_activation_request_.disconnect();
    if (backend) wlr_backend_destroy(backend);
    painter.reset();
    if (allocator) wlr_allocator_destroy(allocator);
    if (renderer) wlr_renderer_destroy(renderer);
    if (output_layout) wlr_output_layout_destroy(output_layout);
    wl_display_destroy(display);
}

bool Server::start(std::string& error) {
    privileged = std::make_unique<PrivilegedGlobals>(display);
    privileged->allow_only(config.privileged_clients);
    backend = wlr_backend_autocreate(display);
    if (!backend) {
        error = "no backend could be created (set WLR_BACKENDS=headless to run without a display)";
        return false;
    }
    renderer = wlr_renderer_autocreate(backend);
    if (!renderer) {
        error = "no renderer could be created (WLR_RENDERER=pixman renders on the CPU)";
        return false;
    }
    wlr_renderer_init_wl_display(renderer, display);
    painter = render::Painter::create(renderer);
    if (!painter) {
        error = "the renderer is neither pixman nor GLES2";
        return false;
    }
    allocator = wlr_allocator_autocreate(backend, renderer);
    if (!allocator) {
        error = "no buffer allocator for this backend and renderer";
        return false;
    }

    compositor = wlr_compositor_create(display, renderer);
    wlr_data_device_manager_create(display);
    wlr_data_control_manager_v1_create(display);
    wlr_primary_selection_v1_device_manager_create(display);
    output_layout = wlr_output_layout_create();
    wlr_xdg_output_manager_v1_create(display, output_layout);
    wlr_screencopy_manager_v1_create(display);
    // Screen recorders that take the output's buffers (privileged); with pixman there are no
    // dmabufs to give, and each frame is refused as the protocol allows.
    wlr_export_dmabuf_manager_v1_create(display);
    // A dialog of one app placed over another's window (a portal's file chooser): the
    // handles are honoured; bubbles have no parent-child stacking beyond them.
    wlr_xdg_foreign_registry* foreign = wlr_xdg_foreign_registry_create(display);
    wlr_xdg_foreign_v1_create(display, foreign);
    wlr_xdg_foreign_v2_create(display, foreign);
    wlr_viewporter_create(display);
    wlr_gamma_control_manager_v1_create(display);
    presentation = wlr_presentation_create(display, backend);
    idle = wlr_idle_create(display);
    idle_inhibit = wlr_idle_inhibit_v1_create(display);
    foreign_toplevels = wlr_foreign_toplevel_manager_v1_create(display);
    xdg_activation_ = wlr_xdg_activation_v1_create(display);
    xdg_activation_request_.connect(&xdg_activation_->events.request_activate, [this](void* data) {
        auto* event = static_cast<wlr_xdg_activation_v1_request_activate_event*>(data);
        if (!wlr_surface_is_xdg_surface(event->surface)) return;
        if (Bubble* b = bubble_of(event->surface)) {
            raise(*b);
            seat->focus(b);
        }
    });

    output_manager = wlr_output_manager_v1_create(display);
    output_power = std::make_unique<OutputPower>(*this);
    session_lock = std::make_unique<SessionLock>(*this);
    const auto apply = [this](void* data, bool test_only) {
        auto* config_in = static_cast<wlr_output_configuration_v1*>(data);
        bool ok = true;
        wlr_output_configuration_head_v1* head;
        wl_list_for_each(head, &config_in->heads, link) {
            wlr_output* o = head->state.output;
            wlr_output_enable(o, head->state.enabled);
            if (head->state.enabled) {
                if (head->state.mode)
                    wlr_output_set_mode(o, head->state.mode);
                else
                    wlr_output_set_custom_mode(o, head->state.custom_mode.width,
                                               head->state.custom_mode.height,
                                               head->state.custom_mode.refresh);
                wlr_output_set_scale(o, head->state.scale);
                wlr_output_set_transform(o, head->state.transform);
            }
            ok = ok && (test_only ? wlr_output_test(o) : wlr_output_commit(o));
            if (test_only) wlr_output_rollback(o);
            if (!test_only && head->state.enabled)
                wlr_output_layout_add(output_layout, o, head->state.x, head->state.y);
        }
        if (ok)
            wlr_output_configuration_v1_send_succeeded(config_in);
        else
            wlr_output_configuration_v1_send_failed(config_in);
        wlr_output_configuration_v1_destroy(config_in);
        if (!test_only) damage_whole();
    };
    output_apply_.connect(&output_manager->events.apply, [apply](void* d) { apply(d, false); });
    output_test_.connect(&output_manager->events.test, [apply](void* d) { apply(d, true); });
    layout_change_.connect(&output_layout->events.change, [this](void*) {
        publish_output_configuration();
        // An output disabled or unplugged: its panels close, and no bubble is left on it.
        if (layer_shell) layer_shell->close_on(nullptr);
        keep_bubbles_on_table();
    });

    // Bubbles are frameless: clients are told the server decorates, and nothing is drawn.
    wlr_server_decoration_manager_set_default_mode(wlr_server_decoration_manager_create(display),
                                                   WLR_SERVER_DECORATION_MANAGER_MODE_SERVER);

    seat = std::make_unique<Seat>(*this);
    idle_inhibitors = std::make_unique<IdleInhibitors>(*this);
    interaction = std::make_unique<Interaction>(*this);
    lasers = std::make_unique<LaserPointers>(*this);
    xdg_shell = std::make_unique<XdgShell>(*this);
    layer_shell = std::make_unique<LayerShell>(*this);
    control = std::make_unique<ControlServer>(*this);

    new_output_.connect(&backend->events.new_output,
                        [this](void* data) { handle_new_output(static_cast<wlr_output*>(data)); });

    const char* socket = wl_display_add_socket_auto(display);
    if (!socket) {
        error = "no Wayland socket could be opened (is XDG_RUNTIME_DIR set and writable?)";
        return false;
    }
    socket_ = socket;
    if (!wlr_backend_start(backend)) {
        error = "the backend does not start";
        return false;
    }
    setenv("WAYLAND_DISPLAY", socket_.c_str(), 1);
    if (config.xwayland) {
        xwayland = std::make_unique<XwaylandShell>(*this);
        if (!xwayland->ok()) xwayland.reset();
    }
    for (const auto& p : config.problems)
        wlr_log(WLR_ERROR, "config: %s (line skipped)", p.text().c_str());
    layout_keeper_.start(loop);
    table_layout = std::make_unique<TableLayout>(*this);
    sensing = std::make_unique<SensingFeed>(*this);
    sensing->configure(config.sensing);
    layout_keeper_.restore_lights();
    return true;
}

void Server::layout_changed() {
    if (table_layout) table_layout->wake();
    save_layout_soon();
}

void Server::save_layout_soon() {
    layout_keeper_.save_soon();
}

LayoutKeeper::Hooks Server::layout_keeper_hooks() {
    LayoutKeeper::Hooks h;
    h.arranging = [this] { return table_layout && table_layout->enabled(); };
    h.pinned = [this](uint32_t id) { return table_layout && table_layout->pinned(id); };
    h.group_of = [this](uint32_t id) {
        return table_layout ? table_layout->group_of(id) : std::vector<uint32_t>{};
    };
    h.pin = [this](uint32_t id) { operations.pin(id, true); };
    h.group = [this](const std::vector<uint32_t>& ids) { operations.group(ids); };
    h.light = [this](uint32_t rgb, double intensity, const SavedBubble& saved) {
        add_light(rgb, intensity, &saved);
    };
    return h;
}

void Server::reload_config() {
    // The file -c named, or the XDG search again: a file made since start is found.
    Config fresh = Config::load(config.requested_path);
    for (const auto& p : fresh.problems)
        wlr_log(WLR_ERROR, "config: %s (line skipped)", p.text().c_str());
    // Autostart commands ran once at start; a reload does not start them again.
    config = std::move(fresh);
    seat->apply_keyboard_config();
    seat->apply_input_config();
    seat->apply_cursor_theme();
    privileged->allow_only(config.privileged_clients);
    for (const auto& out : outputs) {
        // The outputs as the `output` lines now say (one the file no longer names stays).
        if (!config.output_named(out->wlr->name)) continue;
        const bool enabled = stage_output_settings(out->wlr);
        wlr_output_enable(out->wlr, enabled);
        if (!wlr_output_commit(out->wlr)) {
            wlr_log(WLR_ERROR, "output %s refuses its settings", out->wlr->name);
            continue;
        }
        if (enabled)
            place_output(out->wlr);
        else
            wlr_output_layout_remove(output_layout, out->wlr);
    }
    if (table_layout) table_layout->configure();
    if (sensing) sensing->configure(config.sensing);
    lasers->configure();
    damage_whole();
    wlr_log(WLR_INFO, "configuration reloaded from %s; %zu bubbles kept", config.source.c_str(),
            table_.bubbles().size());
}

void Server::spawn(const std::string& command) const {
    if (!spawn_detached({"/bin/sh", "-c", command}))
        wlr_log(WLR_ERROR, "cannot start '%s'", command.c_str());
}

// The configuration's `output` settings for this output, staged for its next commit;
// false when it is to be disabled.
bool Server::stage_output_settings(wlr_output* o) {
    const OutputSettings* want = config.output_named(o->name);
    if (!want) return true;
    if (want->width) {
        // The mode of that size (and rate) the output lists; a custom one where it has none.
        wlr_output_mode* best = nullptr;
        wlr_output_mode* m;
        wl_list_for_each(m, &o->modes, link) {
            if (m->width != *want->width || m->height != *want->height) continue;
            if (!want->refresh || std::abs(m->refresh / 1000.0 - *want->refresh) < 0.5) best = m;
        }
        if (best)
            wlr_output_set_mode(o, best);
        else
            wlr_output_set_custom_mode(o, *want->width, *want->height,
                                       want->refresh ? int(*want->refresh * 1000) : 0);
    }
    if (want->scale) wlr_output_set_scale(o, float(*want->scale));
    if (want->transform) wlr_output_set_transform(o, wl_output_transform(*want->transform));
    return want->enabled.value_or(true);
}

void Server::place_output(wlr_output* o) {
    const OutputSettings* want = config.output_named(o->name);
    if (want && want->x)
        wlr_output_layout_add(output_layout, o, *want->x, *want->y);
    else
        wlr_output_layout_add_auto(output_layout, o);
}

void Server::handle_new_output(wlr_output* o) {
    wlr_output_init_render(o, allocator, renderer);
    if (wlr_output_mode* mode = wlr_output_preferred_mode(o)) wlr_output_set_mode(o, mode);
    if (wlr_output_is_headless(o))
        wlr_output_set_custom_mode(o, config.headless_width, config.headless_height, 0);
    const bool enabled = stage_output_settings(o);
    wlr_output_enable(o, enabled);
    if (!wlr_output_commit(o)) {
        wlr_log(WLR_ERROR, "output %s does not start with its settings", o->name);
        return;
    }
    outputs.push_back(std::make_unique<Output>(*this, o));
    if (enabled) place_output(o);
    wlr_log(WLR_INFO, "output %s: %dx%d", o->name, o->width, o->height);
}

void Server::remove_output(Output& output) {
    // Its damage tracking is gone already: it leaves the list before its panels close
    // (which damages what remains).
    wlr_output* gone = output.wlr;
    outputs.remove_if([&](const auto& o) { return o.get() == &output; });
    if (layer_shell) layer_shell->close_on(gone);
    publish_output_configuration();
}

void Server::keep_bubbles_on_table() {
    if (wl_list_empty(&output_layout->outputs)) return; // nowhere to go: they wait
    bool moved = false;
    for (const auto& b : table_.bubbles()) {
        if (!b->has_warp()) continue;
        const warp::Vec2 centre = b->content_to_table().apply(b->geometry().S.centroid());
        if (wlr_output_layout_output_at(output_layout, centre.x(), centre.y())) continue;
        // To the nearest output, all of it on that output where it fits.
        double x = 0, y = 0;
        wlr_output_layout_closest_point(output_layout, nullptr, centre.x(), centre.y(), &x, &y);
        const warp::Rect out = output_box_at({x, y});
        const warp::Rect bounds = b->table_bounds();
        const double hw = std::min((bounds.x1 - bounds.x0) / 2, (out.x1 - out.x0) / 2);
        const double hh = std::min((bounds.y1 - bounds.y0) / 2, (out.y1 - out.y0) / 2);
        const warp::Vec2 to{std::clamp(x, out.x0 + hw, out.x1 - hw),
                            std::clamp(y, out.y0 + hh, out.y1 - hh)};
        damage_bubble(*b);
        warp::Similarity pose = b->pose();
        pose.translation += to - centre;
        b->set_pose(pose);
        damage_bubble(*b);
        wlr_log(WLR_INFO, "bubble %u: its output went; now at (%.0f, %.0f)", b->id(), to.x(),
                to.y());
        moved = true;
    }
    if (moved) layout_changed();
}

void Server::publish_output_configuration() {
    wlr_output_configuration_v1* cfg = wlr_output_configuration_v1_create();
    for (const auto& out : outputs) {
        wlr_output_configuration_head_v1* head =
            wlr_output_configuration_head_v1_create(cfg, out->wlr);
        wlr_box box{};
        if (const wlr_box* b_ = wlr_output_layout_get_box(output_layout, out->wlr)) box = *b_;
        // A blanked output is still part of the table (sway reports it so too).
        head->state.enabled = out->wlr->enabled || out->powered_off();
        head->state.x = box.x;
        head->state.y = box.y;
    }
    wlr_output_manager_v1_set_configuration(output_manager, cfg);
}

warp::Rect Server::table_box() const {
    wlr_box box{};
    if (const wlr_box* b_ = wlr_output_layout_get_box(output_layout, nullptr)) box = *b_;
    if (box.width <= 0 || box.height <= 0)
        return {0, 0, double(config.headless_width), double(config.headless_height)};
    return {double(box.x), double(box.y), double(box.x + box.width), double(box.y + box.height)};
}

Bubble* Server::add_bubble(Content& content, bool restore_saved, const SavedBubble* layout) {
    const wlr_box geo = content.geometry();
    warp::WarpParams params;
    params.V_delta = config.V_delta;
    params.field_M = config.field_columns;
    params.field_N = config.field_rows;
    auto bubble = table_.make_bubble(content, config.focus_shape, params);
    if (!bubble->update_size(geo.width, geo.height))
        wlr_log(WLR_INFO, "bubble %u: waits for a usable size (now %dx%d)", bubble->id(), geo.width,
                geo.height);
    const SavedBubble* saved = layout ? (layout_keeper_.apply(*bubble, *layout) ? layout : nullptr)
                               : restore_saved ? layout_keeper_.restore(*bubble)
                                               : nullptr;
    if (!saved) place(*bubble);
    Bubble* b = &table_.put(std::move(bubble));
    if (table_layout) table_layout->wake();
    wlr_log(WLR_INFO, "bubble %u: %s '%s' (%s)", b->id(), content.kind(), content.app_id().c_str(),
            content.title().c_str());
    if (saved && saved->cut) {
        // It was in the cut buffer: it goes back there, its client hidden.
        cut_bubble(*b, false);
        return nullptr;
    }
    if (saved) layout_keeper_.restore_arrangement(*b, *saved);
    return b;
}

warp::Rect Server::output_box_at(const warp::Vec2& at) const {
    double x = 0, y = 0;
    wlr_output_layout_closest_point(output_layout, nullptr, at.x(), at.y(), &x, &y);
    wlr_output* out = wlr_output_layout_output_at(output_layout, x, y);
    const wlr_box* b = out ? wlr_output_layout_get_box(output_layout, out) : nullptr;
    if (!b) return table_box();
    return {double(b->x), double(b->y), double(b->x + b->width), double(b->y + b->height)};
}

warp::Rect Server::usable_box() const {
    return layer_shell ? layer_shell->usable_area(table_box()) : table_box();
}

// New bubbles go where they have the most room (the layout engine knows the obstacles and
// the outlines); without it, or with no room anywhere, where they overlap the others' boxes
// least, nearest the table's centre when several spots are equally free.
void Server::place(Bubble& bubble) {
    const warp::Rect table = usable_box();
    // With the layout engine: the place with the most room among obstacles and bubbles.
    if (table_layout && table_layout->enabled() && bubble.has_warp()) {
        warp::Polygon outline = bubble.outline_table();
        for (warp::Vec2& p : outline) p -= bubble.pose().translation;
        if (const auto at = table_layout->roomiest(outline, table, &bubble)) {
            warp::Similarity pose = bubble.pose();
            pose.translation = {std::round(at->x()), std::round(at->y())};
            bubble.set_pose(pose);
            return;
        }
    }
    const double w = bubble.has_warp() ? bubble.geometry().content_w : 400;
    const double h = bubble.has_warp() ? bubble.geometry().content_h : 300;
    const double span_x = std::max(0.0, table.width() - w),
                 span_y = std::max(0.0, table.height() - h);
    const int steps = 12;
    double best_cost = INFINITY;
    warp::Vec2 best(table.x0 + span_x / 2, table.y0 + span_y / 2);
    for (int j = 0; j <= steps; ++j) {
        for (int i = 0; i <= steps; ++i) {
            const warp::Vec2 at(table.x0 + span_x * i / steps, table.y0 + span_y * j / steps);
            const warp::Rect mine{at.x(), at.y(), at.x() + w, at.y() + h};
            double overlap = 0;
            for (const auto& other : table_.bubbles()) {
                const warp::Rect o = other->table_bounds();
                const double ox = std::min(mine.x1, o.x1) - std::max(mine.x0, o.x0);
                const double oy = std::min(mine.y1, o.y1) - std::max(mine.y0, o.y0);
                if (ox > 0 && oy > 0) overlap += ox * oy;
            }
            const warp::Vec2 centre = table.center() - mine.center();
            const double cost = overlap + 1e-3 * centre.squaredNorm();
            if (cost < best_cost) {
                best_cost = cost;
                best = at;
            }
        }
    }
    warp::Similarity pose;
    pose.translation = {std::round(best.x()), std::round(best.y())};
    bubble.set_pose(pose);
}

Annotations& Server::annotations_of(const Content& content) {
    return table_.annotations_of(content);
}

Annotations* Server::find_annotations(const Content& content) const {
    return table_.find_annotations(content);
}

void Server::hide_content(Content& content) {
    table_.hide_content(content);
}

Content* Server::take_hidden_content() {
    return table_.take_hidden_content();
}

Bubble* Server::add_light(uint32_t rgb, double intensity, const SavedBubble* layout) {
    Light& light = table_.add_light(rgb, intensity, [this](Light& gone) { remove_light(gone); });
    Bubble* b = add_bubble(light, false, layout);
    if (b && b->has_warp()) return b;
    // A saved light that was in the cut buffer went back there.
    if (!table_.in_cut_buffer(light)) remove_light(light);
    return nullptr;
}

void Server::remove_light(Light& light) {
    table_.remove_light(light);
    save_layout_soon(); // it is put out for good
}

void Server::remove_bubbles_of(const Content& content) {
    table_.remove_content(content);
}

Bubble* Server::clone_bubble(const Bubble& original) {
    Bubble& b = table_.clone(original, config.focus_shape);
    wlr_log(WLR_INFO, "bubble %u: a clone of bubble %u", b.id(), original.id());
    return &b;
}

void Server::remove_bubble(Bubble& bubble) {
    table_.remove(bubble);
}

void Server::cut_bubble(Bubble& bubble, bool first) {
    table_.cut(bubble, first); // the layout keeper saves
}

size_t Server::bubbles_showing(const Content& content) const {
    return table_.showing(content);
}

Bubble* Server::find_bubble(uint32_t id) const {
    return table_.find(id);
}

Bubble* Server::bubble_of(const Content& content) const {
    return table_.bubble_of(content);
}

Bubble* Server::popup_host(const Content& content) const {
    return table_.topmost_of(content);
}

std::vector<PlacedPopup> Server::popups_of(const Bubble& bubble) const {
    // Asked on every motion, commit and frame for every bubble: most windows have no popup,
    // which is told without the search for the host.
    std::vector<PopupTree> trees = bubble.content().popups();
    if (trees.empty() || popup_host(bubble.content()) != &bubble) return {};
    return place_popups(bubble, trees, [this](const warp::Vec2& at) { return output_box_at(at); });
}

void Server::popups_changed(const Content& content) {
    const Bubble* host = popup_host(content);
    const warp::Rect now = host ? extent_of(popups_of(*host)) : warp::Rect{};
    warp::Rect& last = popup_extents_[&content];
    damage_table(last);
    damage_table(now);
    last = now;
    if (!now.valid()) popup_extents_.erase(&content);
}

Bubble* Server::bubble_of(const wlr_surface* surface) const {
    return table_.bubble_of(surface);
}

Bubble* Server::bubble_at(const warp::Vec2& table, ContentHit* hit) const {
    return table_.bubble_at(table, hit);
}

void Server::raise(Bubble& bubble) {
    table_.raise(bubble);
}

void Server::lower(Bubble& bubble) {
    table_.lower(bubble);
}

void Server::TableEvents::bubble_added(Bubble& bubble) {
    server.damage_bubble(bubble);
}

void Server::TableEvents::bubble_leaving(Bubble& bubble) {
    server.damage_bubble(bubble); // its popups too, while it hangs them
}

void Server::TableEvents::bubble_left(Bubble& bubble, const char* why) {
    server.seat->bubble_going(bubble);
    if (server.table_layout) server.table_layout->wake();
    wlr_log(WLR_INFO, "bubble %u: %s", bubble.id(), why);
}

// Restacking may move a content's popups from one of its bubbles to another (they hang from
// the topmost): where they hung and where they hang now are drawn again.
void Server::TableEvents::bubble_restacking(Bubble& bubble) {
    if (Bubble* host = server.popup_host(bubble.content())) server.damage_bubble(*host);
}

void Server::TableEvents::bubble_restacked(Bubble& bubble) {
    server.damage_bubble(bubble);
    if (Bubble* host = server.popup_host(bubble.content()); host && host != &bubble)
        server.damage_bubble(*host);
}

void Server::send_outputs(const Content& content) {
    // wl_surface.enter and leave: the outputs any bubble of the content shows on, so that a
    // client renders at their scale (wlroots sends each only when it changes).
    for (const auto& out : outputs) {
        const wlr_box* box = wlr_output_layout_get_box(output_layout, out->wlr);
        if (!box) continue;
        bool on = false;
        for (const auto& b : table_.bubbles()) {
            if (&b->content() != &content || !b->has_warp()) continue;
            const warp::Rect t = b->table_bounds();
            on = on || (t.x0 < box->x + box->width && t.x1 > box->x &&
                        t.y0 < box->y + box->height && t.y1 > box->y);
        }
        content.for_each_any_surface([&](wlr_surface* s) {
            if (on)
                wlr_surface_send_enter(s, out->wlr);
            else
                wlr_surface_send_leave(s, out->wlr);
        });
        content.set_on_output(out->wlr, on);
    }
}

void Server::content_committed(const Content& content, wlr_surface* surface) {
    ++commits_handled_;
    send_outputs(content);
    for (const auto& b : table_.bubbles()) {
        if (&b->content() != &content) continue;
        const wlr_box geo = content.geometry();
        const warp::Rect before = damage_extent(*b);
        if (b->update_size(geo.width, geo.height)) {
            damage_table(before);
            seat->content_resized(*b);
            damage_bubble(*b);
            if (table_layout) table_layout->wake();
            continue;
        }
        if (!b->has_warp()) continue;
        // A popup is drawn 1:1, and may have moved or grown its tree: the tree's old and new
        // places.
        bool popup = false;
        for (const PlacedPopup& p : popups_of(*b)) popup = popup || p.surface == surface;
        if (popup) {
            popups_changed(content);
            continue;
        }
        // Only what the client redrew, mapped through the warp.
        double sx = 0, sy = 0;
        bool found = false;
        content.for_each_surface([&](wlr_surface* s, double x, double y) {
            if (s == surface) sx = x, sy = y, found = true;
        });
        if (!found) continue;
        pixman_region32_t damage;
        pixman_region32_init(&damage);
        wlr_surface_get_effective_damage(surface, &damage);
        const pixman_box32_t* e = pixman_region32_extents(&damage);
        const bool empty = !pixman_region32_not_empty(&damage);
        // Texture coordinates to the mesh's content frame: plus the focus offset.
        const warp::Vec2 f = b->geometry().focus_offset;
        const warp::Rect content_damage{sx + e->x1 + f.x(), sy + e->y1 + f.y(), sx + e->x2 + f.x(),
                                        sy + e->y2 + f.y()};
        pixman_region32_fini(&damage);
        if (empty) continue;
        for (const auto& out : outputs) out->damage_content(*b, content_damage);
    }
}

void Server::damage_table(const warp::Rect& box) {
    if (!(box.x1 > box.x0)) return;
    for (const auto& out : outputs) out->damage_table(box);
}

warp::Rect Server::damage_extent(const Bubble& bubble) const {
    const warp::Rect bounds = bubble.table_bounds();
    const warp::Rect popups = extent_of(popups_of(bubble));
    if (!popups.valid()) return bounds;
    if (!bounds.valid()) return popups;
    return bounds.united(popups);
}

void Server::damage_bubble(const Bubble& bubble) {
    damage_table(damage_extent(bubble));
}

void Server::damage_whole() {
    for (const auto& out : outputs) out->damage_whole();
}

void Server::surfaces_sampled(Output& output) {
    for (const auto& b : table_.bubbles())
        b->content().for_each_any_surface([&](wlr_surface* s) {
            wlr_presentation_surface_sampled_on_output(presentation, s, output.wlr);
        });
}

void Server::frame_done(Output& output, const timespec& when) {
    for (const auto& b : table_.bubbles())
        b->content().for_each_any_surface(
            [&](wlr_surface* s) { wlr_surface_send_frame_done(s, &when); });
    layer_shell->frame_done(output, when);
    session_lock->frame_done(output, when);
    if (wlr_drag_icon* icon = seat->drag_icon(); icon && icon->mapped)
        wlr_surface_send_frame_done(icon->surface, &when);
    seat->input_method().for_each_popup(
        [&](wlr_surface* popup, const warp::Vec2&) { wlr_surface_send_frame_done(popup, &when); });
}

} // namespace bubbles
