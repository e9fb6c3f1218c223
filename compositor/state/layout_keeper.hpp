// Saved layouts at work: the layout of every bubble on the table (and in the cut buffer)
// written shortly after it changes, and given back to an app's bubble when the app returns
// with the window size it had; lights lit again at start; pins and groups formed again as
// their members come back. It reads the table and, for pins and groups, asks the layout
// engine through its hooks; what it writes goes through LayoutStore.
#pragma once

#include "layout_store.hpp"

#include "compositor/config/config.hpp"
#include "compositor/table/table.hpp"
#include "compositor/util/timer.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bubbles {

class LayoutKeeper : public TableObserver {
public:
    // What it needs of the rest of the compositor: the layout engine's pins and groups (none
    // while it is off), and how a light is lit.
    struct Hooks {
        std::function<bool()> arranging;                         // the layout engine runs
        std::function<bool(uint32_t)> pinned;                    // of a bubble id
        std::function<std::vector<uint32_t>(uint32_t)> group_of; // the others of its group
        std::function<void(uint32_t)> pin;
        std::function<void(const std::vector<uint32_t>&)> group;
        std::function<void(uint32_t rgb, double intensity, const SavedBubble&)> light;
    };
    LayoutKeeper(Table& table, const Config& config, Hooks hooks);
    ~LayoutKeeper() override;
    LayoutKeeper(const LayoutKeeper&) = delete;
    LayoutKeeper& operator=(const LayoutKeeper&) = delete;

    // Reads the saved layout (a problem is reported once, on stderr too), and from then on
    // saves on the loop.
    void start(wl_event_loop* loop);
    // No more saving (the loop is about to go).
    void stop() { timer_.reset(); }
    // Lights the saved lights again.
    void restore_lights();

    // Saved shortly (several changes in a row make one write), or now.
    void save_soon();
    void save();
    // How saving goes: an error (while it fails) is reported once and the save is tried
    // again until it succeeds.
    struct SaveStatus {
        uint64_t saves = 0, failures = 0;
        std::string error;
    };
    const SaveStatus& status() const { return status_; }
    const std::string& path() const { return store_.path(); }

    // The saved layout of the bubble's app, applied when the window has the size it had;
    // null when there is none (or it does not fit).
    const SavedBubble* restore(Bubble& bubble);
    // Gives the bubble a saved geometry, parameters, pose and annotations; false (and the
    // bubble as it was) when they do not fit it.
    bool apply(Bubble& bubble, const SavedBubble& saved);
    // Pin and group from a saved layout, once the bubble is on the table.
    void restore_arrangement(Bubble& bubble, const SavedBubble& saved);

    void cut_buffer_changed() override { save_soon(); }

private:
    // Whether a saved layout belongs to this app (the config's restore-match).
    bool same_app(const std::string& app_id, const std::string& title,
                  const SavedBubble& saved) const;
    // The saved name of the bubble's group (empty when it is in none).
    std::string group_name(const Bubble& bubble) const;

    Table& table_;
    const Config& config_;
    Hooks hooks_;
    LayoutStore store_;
    // Of the bubbles on the table, and of apps that are gone for now.
    std::vector<SavedBubble> saved_;
    std::unique_ptr<Timer> timer_;
    SaveStatus status_;
    std::map<std::string, std::vector<uint32_t>> returning_groups_;
};

} // namespace bubbles
