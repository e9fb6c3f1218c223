// The one Server: the Wayland display, the wlroots backend and renderer, every protocol
// global, the outputs, the seat, and the bubbles in stacking order. All of it lives on the
// main thread's event loop.
#pragma once

#include "bubble/bubble.hpp"
#include "bubble/popup_placement.hpp"
#include "config/config.hpp"
#include "ops/annotations.hpp"
#include "ops/operations.hpp"
#include "render/draw_mesh.hpp"
#include "render/painter.hpp"
#include "state/layout_keeper.hpp"
#include "table/table.hpp"
#include "util/listener.hpp"
#include "util/timer.hpp"
#include "wlr.hpp"

#include <list>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bubbles {

class Output;
class Seat;
class IdleInhibitors;
class TouchScript;
class TabletScript;
class TouchpadScript;
class XdgShell;
class XwaylandShell;
class LayerShell;
class ControlServer;
class TableLayout;
class SensingFeed;
class Light;
class LaserPointers;
class Interaction;
class PrivilegedGlobals;
class OutputPower;
class SessionLock;

class Server {
public:
    explicit Server(Config config);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    // Opens the socket and starts the backend; false with a message on failure.
    bool start(std::string& error);
    void run() { wl_display_run(display); }
    void terminate() { wl_display_terminate(display); }
    const std::string& socket() const { return socket_; }
    // Re-reads the configuration (SIGHUP); every bubble stays.
    void reload_config();
    // Runs a shell command with the compositor's environment.
    void spawn(const std::string& command) const;

    void remove_output(Output& output);

    // The layout changed: the layout engine looks at it, and it is saved shortly (several
    // changes in a row make one write).
    void layout_changed();
    void save_layout_soon();
    // How saving goes (for `bubblectl stats`).
    using SaveStatus = LayoutKeeper::SaveStatus;
    const SaveStatus& save_status() const { return layout_keeper_.status(); }
    const std::string& layout_path() const { return layout_keeper_.path(); }

    // Bubbles
    // A bubble for the content; null when a saved layout puts it straight into the cut
    // buffer. restore_saved: the app's saved layout if it has one; layout: this one.
    Bubble* add_bubble(Content& content, bool restore_saved = true,
                       const SavedBubble* layout = nullptr);
    void remove_bubbles_of(const Content& content);
    // A second bubble showing the same content, above the original.
    Bubble* clone_bubble(const Bubble& original);
    // Removes one bubble; its content stays (see Operations::remove for the last one).
    void remove_bubble(Bubble& bubble);
    size_t bubbles_showing(const Content& content) const;
    // Contents kept running without a bubble (deleted with last-bubble hide): the
    // unassigned contents a traced bubble takes.
    void hide_content(Content& content);
    Content* take_hidden_content();
    // The cut buffer: bubbles taken off the table, their content kept alive and hidden.
    void cut_bubble(Bubble& bubble, bool first);
    const std::vector<std::unique_ptr<Bubble>>& cut_buffer() const { return table_.cut_buffer(); }
    // Lights: contents of their own, owned here. A new light gets a bubble (null when the
    // bubble cannot be made); removing one takes its bubbles off the table.
    Bubble* add_light(uint32_t rgb, double intensity, const SavedBubble* layout = nullptr);
    void remove_light(Light& light);
    // The annotations of a content (made on first use), or null when it has none.
    Annotations& annotations_of(const Content& content);
    Annotations* find_annotations(const Content& content) const;
    Bubble* find_bubble(uint32_t id) const;
    Bubble* bubble_of(const Content& content) const;
    // The (first) bubble whose content's main surface this is.
    Bubble* bubble_of(const wlr_surface* surface) const;
    Bubble* bubble_at(const warp::Vec2& table, ContentHit* hit = nullptr) const;
    // The bubble a content's popups hang from: the topmost that shows it (a click brings the
    // bubble clicked to the front).
    Bubble* popup_host(const Content& content) const;
    // The bubble's popups placed on the table, back to front (none unless it is the host).
    std::vector<PlacedPopup> popups_of(const Bubble& bubble) const;
    // A content's popups changed (one mapped, went, moved or drew): where they were and where
    // they are now are drawn again (a tree slides whole when a submenu reaches an edge).
    void popups_changed(const Content& content);
    void raise(Bubble& bubble);
    void lower(Bubble& bubble);
    // The client's size changed, or its surfaces committed.
    void content_committed(const Content& content, wlr_surface* surface);
    // How many commits of windows' surfaces were handled (bubblectl stats): what a client
    // sent is seen to arrive.
    uint64_t commits_handled() const { return commits_handled_; }
    const std::vector<std::unique_ptr<Bubble>>& bubbles() const { return table_.bubbles(); }
    // The table model itself: what it announces, parts subscribe to.
    Table& table() { return table_; }
    const Table& table() const { return table_; }

    // Damage, in table coordinates.
    void damage_table(const warp::Rect& box);
    void damage_bubble(const Bubble& bubble);
    // What a bubble covers on the table: its outline's bounds and, where it hangs its
    // content's popups, theirs (taken before a change, damaged after it).
    warp::Rect damage_extent(const Bubble& bubble) const;
    void damage_whole();
    // The bounding box of every output, in table coordinates.
    warp::Rect table_box() const;
    // The configuration's `output` lines: staged for an output's next commit (false: it is
    // to be off), and its place in the layout.
    bool stage_output_settings(wlr_output* output);
    void place_output(wlr_output* output);
    // Tells the content's surfaces which outputs its bubbles show on.
    void send_outputs(const Content& content);
    // The box of the output at a table point (the nearest one off every output).
    warp::Rect output_box_at(const warp::Vec2& at) const;
    // The table less what panels keep for themselves (layer-shell exclusive zones).
    warp::Rect usable_box() const;

    // Presentation feedback for the surfaces an output is about to show (before its
    // commit), and frame callbacks once it has.
    void surfaces_sampled(Output& output);
    void frame_done(Output& output, const timespec& when);

    wl_display* display = nullptr;
    wl_event_loop* loop = nullptr;
    wlr_backend* backend = nullptr;
    wlr_renderer* renderer = nullptr;
    wlr_allocator* allocator = nullptr;
    wlr_compositor* compositor = nullptr;
    wlr_output_layout* output_layout = nullptr;
    wlr_presentation* presentation = nullptr;
    wlr_idle* idle = nullptr;
    wlr_idle_inhibit_manager_v1* idle_inhibit = nullptr;
    wlr_foreign_toplevel_manager_v1* foreign_toplevels = nullptr;
    wlr_output_manager_v1* output_manager = nullptr;
    std::unique_ptr<OutputPower> output_power;
    // ext-session-lock-v1: while locked only the locker's surfaces show and take input.
    std::unique_ptr<SessionLock> session_lock;
    std::unique_ptr<render::Painter> painter;
    Config config;

    std::list<std::unique_ptr<Output>> outputs;
    std::unique_ptr<Seat> seat;
    std::unique_ptr<IdleInhibitors> idle_inhibitors;
    std::unique_ptr<XdgShell> xdg_shell;
    std::unique_ptr<XwaylandShell> xwayland;
    std::unique_ptr<LayerShell> layer_shell;
    std::unique_ptr<ControlServer> control;
    // Which clients are offered the privileged globals.
    std::unique_ptr<PrivilegedGlobals> privileged;
    // The rigid-body layout of the bubbles on the table.
    std::unique_ptr<TableLayout> table_layout;
    std::unique_ptr<SensingFeed> sensing;
    // Laser pointers as pointer devices, from the camera's tracks or a script.
    std::unique_ptr<LaserPointers> lasers;
    // Every pointer's interaction mode and pie menu.
    std::unique_ptr<Interaction> interaction;
    // A scripted touch screen, made by the first `bubblectl touch play`.
    std::unique_ptr<TouchScript> touch_script;
    std::unique_ptr<TabletScript> tablet_script;
    std::unique_ptr<TouchpadScript> touchpad_script;
    // Every bubble operation; the control protocol and the user interfaces call these.
    Operations operations{*this};

private:
    void handle_new_output(wlr_output* output);
    void publish_output_configuration();
    // A bubble whose centre lies on no output (its output went) comes to the nearest one.
    void keep_bubbles_on_table();
    void place(Bubble& bubble);

    // What the table announces, shown: its pixels repainted, the seat and the layout told.
    struct TableEvents : TableObserver {
        explicit TableEvents(Server& s)
            : server(s) {}
        void bubble_added(Bubble& bubble) override;
        void bubble_leaving(Bubble& bubble) override;
        void bubble_left(Bubble& bubble, const char* why) override;
        void bubble_restacking(Bubble& bubble) override;
        void bubble_restacked(Bubble& bubble) override;
        Server& server;
    };

    LayoutKeeper::Hooks layout_keeper_hooks();

    std::string socket_;
    Table table_;
    TableEvents table_events_{*this};
    // Saved layouts: of the bubbles on the table, and of apps that are gone for now.
    LayoutKeeper layout_keeper_{table_, config, layout_keeper_hooks()};
    // Where each content's popups were last drawn (a key only: never dereferenced).
    std::map<const Content*, warp::Rect> popup_extents_;
    uint64_t commits_handled_ = 0;
    Listener new_output_, layout_change_, output_apply_, output_test_;
    Listener xdg_activation_request_;
    wlr_xdg_activation_v1* xdg_activation_ = nullptr;
};

} // namespace bubbles
