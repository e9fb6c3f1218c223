// The configuration installed with bubbles (data/config), for the tests that run the session
// as people get it: its text, its key bindings, and keys pressed through a virtual keyboard.
#pragma once

#include "harness.hpp"

#include <string>
#include <vector>

namespace bubbles::test {

// The installed configuration, and what a test adds after it.
std::string shipped_config(const std::string& extra = "");

// A "bind" line of data/config: its keys as written ("Super+Shift+c") and its action.
struct ShippedBinding {
    std::string keys, action;
};
std::vector<ShippedBinding> shipped_bindings();

// Keys through wtype: modifiers held around one key ("logo", "shift", "ctrl", "alt").
CommandResult keys(Session& s, const std::vector<std::string>& mods, const std::string& key);
// A binding's keys as the config writes them ("Super+bracketright"), pressed.
CommandResult press(Session& s, const std::string& binding);

// A modifier held down through a virtual keyboard for as long as this lives (or until
// let_go): a drag with Super held does not race a timer. Waits until the seat holds it.
class HeldModifier {
public:
    HeldModifier(Session& s, const std::string& modifier);
    ~HeldModifier();
    HeldModifier(const HeldModifier&) = delete;
    HeldModifier& operator=(const HeldModifier&) = delete;
    bool held() const { return held_; }
    // Releases it; true once the seat no longer holds it.
    bool let_go();

private:
    Session& session_;
    std::string modifier_;
    Process* keyboard_ = nullptr;
    bool held_ = false;
};

} // namespace bubbles::test
