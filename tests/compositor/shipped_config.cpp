#include "shipped_config.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <map>
#include <sstream>

namespace bubbles::test {

std::string shipped_config(const std::string& extra) {
    std::ifstream in(BUBBLES_DEFAULT_CONFIG);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_FALSE(text.str().empty()) << "cannot read " << BUBBLES_DEFAULT_CONFIG;
    return text.str() + "\nedge-scroll off\n" + extra;
}

std::vector<ShippedBinding> shipped_bindings() {
    std::ifstream in(BUBBLES_DEFAULT_CONFIG);
    std::vector<ShippedBinding> out;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string directive, keys, action;
        if (!(words >> directive >> keys) || directive != "bind") continue;
        std::getline(words >> std::ws, action);
        out.push_back({keys, action});
    }
    return out;
}

CommandResult keys(Session& s, const std::vector<std::string>& mods, const std::string& key) {
    std::string cmd = "wtype";
    for (const auto& m : mods) cmd.append(" -M ").append(m);
    cmd.append(" -k ").append(key);
    for (auto m = mods.rbegin(); m != mods.rend(); ++m) cmd.append(" -m ").append(*m);
    return s.run(cmd);
}

CommandResult press(Session& s, const std::string& binding) {
    static const std::map<std::string, std::string> modifier_of = {
        {"Super", "logo"}, {"Shift", "shift"}, {"Ctrl", "ctrl"}, {"Alt", "alt"}};
    std::vector<std::string> mods;
    std::string rest = binding;
    for (size_t plus; (plus = rest.find('+')) != std::string::npos;) {
        const auto m = modifier_of.find(rest.substr(0, plus));
        EXPECT_NE(m, modifier_of.end()) << "no modifier in " << binding;
        if (m != modifier_of.end()) mods.push_back(m->second);
        rest = rest.substr(plus + 1);
    }
    return keys(s, mods, rest);
}

HeldModifier::HeldModifier(Session& s, const std::string& modifier)
    : session_(s)
    , modifier_(modifier) {
    // wtype sleeps with the modifier down; a minute is longer than any test holds it.
    keyboard_ = &s.spawn("wtype -M " + modifier + " -s 60000 -m " + modifier);
    held_ = s.wait_modifier(modifier);
}

HeldModifier::~HeldModifier() {
    let_go();
}

bool HeldModifier::let_go() {
    if (!keyboard_) return !held_;
    // The virtual keyboard goes with its client, and the seat lets go of what it held.
    keyboard_->signal(SIGTERM);
    keyboard_->wait(5);
    keyboard_ = nullptr;
    held_ = !session_.wait_seat(
        [&](const json& seat) {
            const json& mods = seat["modifiers"];
            return std::find(mods.begin(), mods.end(), modifier_) == mods.end();
        },
        10);
    return !held_;
}

} // namespace bubbles::test
