// The `input` directive: libinput's settings for pointing devices, as sway's `input` block
// gives them (one setting a line here). A line names the devices it is for: every one
// (`*`), a kind (`type:touchpad`, `type:pointer`, `type:touch`), or one device by the name
// libinput gives it. Later lines add to earlier ones for the same devices; a device takes
// the `*` lines, then its kind's, then its own, so the most particular wins.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace bubbles {

struct InputSettings {
    std::string devices; // "*", "type:touchpad", "type:pointer", "type:touch" or a name
    std::optional<bool> tap, natural_scroll, disable_while_typing, left_handed, middle_emulation;
    enum class AccelProfile { flat, adaptive };
    std::optional<AccelProfile> accel_profile;
    std::optional<double> pointer_accel; // -1 to 1
    enum class ScrollMethod { none, two_finger, edge, on_button_down };
    std::optional<ScrollMethod> scroll_method;

    // Sets what `other` sets (a later line for the same devices).
    void add(const InputSettings& other);
    bool operator==(const InputSettings&) const = default;
};

// What a device of that kind ("touchpad", "pointer", "touch") and name is given: the `*`
// lines, then its kind's, then its own, merged.
InputSettings settings_for(const std::vector<InputSettings>& lines, const std::string& kind,
                           const std::string& name);

// The words after `input`: DEVICES SETTING VALUE. The settings, or what is wrong.
std::variant<InputSettings, std::string> parse_input_settings(const std::vector<std::string>& args);

} // namespace bubbles
