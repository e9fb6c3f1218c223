#include "input_settings.hpp"

#include <charconv>
#include <cmath>
#include <map>

namespace bubbles {

void InputSettings::add(const InputSettings& other) {
    const auto take = [](auto& mine, const auto& theirs) {
        if (theirs) mine = theirs;
    };
    take(tap, other.tap);
    take(natural_scroll, other.natural_scroll);
    take(disable_while_typing, other.disable_while_typing);
    take(left_handed, other.left_handed);
    take(middle_emulation, other.middle_emulation);
    take(accel_profile, other.accel_profile);
    take(pointer_accel, other.pointer_accel);
    take(scroll_method, other.scroll_method);
}

InputSettings settings_for(const std::vector<InputSettings>& lines, const std::string& kind,
                           const std::string& name) {
    InputSettings merged;
    for (const std::string& which : {std::string("*"), "type:" + kind, name})
        for (const InputSettings& line : lines)
            if (line.devices == which) merged.add(line);
    return merged;
}

namespace {

const char* const usage = "'input' wants DEVICES SETTING VALUE: DEVICES is *, type:touchpad, "
                          "type:pointer, type:touch or a device's name";

std::optional<bool> enabled(const std::string& v) {
    if (v == "enabled" || v == "on") return true;
    if (v == "disabled" || v == "off") return false;
    return std::nullopt;
}

} // namespace

std::variant<InputSettings, std::string>
parse_input_settings(const std::vector<std::string>& args) {
    if (args.size() != 3) return std::string(usage);
    InputSettings s;
    s.devices = args[0];
    if (s.devices.rfind("type:", 0) == 0 && s.devices != "type:touchpad" &&
        s.devices != "type:pointer" && s.devices != "type:touch")
        return "'input' does not know the kind '" + s.devices.substr(5) +
               "' (touchpad, pointer or touch)";
    const std::string& key = args[1];
    const std::string& value = args[2];
    static const std::map<std::string, std::optional<bool> InputSettings::*> switches = {
        {"tap", &InputSettings::tap},
        {"natural_scroll", &InputSettings::natural_scroll},
        {"dwt", &InputSettings::disable_while_typing},
        {"left_handed", &InputSettings::left_handed},
        {"middle_emulation", &InputSettings::middle_emulation},
    };
    if (const auto it = switches.find(key); it != switches.end()) {
        const auto on = enabled(value);
        if (!on) return "'input' " + key + " wants enabled or disabled, not '" + value + "'";
        s.*(it->second) = *on;
        return s;
    }
    if (key == "accel_profile") {
        if (value == "flat")
            s.accel_profile = InputSettings::AccelProfile::flat;
        else if (value == "adaptive")
            s.accel_profile = InputSettings::AccelProfile::adaptive;
        else
            return "'input' accel_profile wants flat or adaptive, not '" + value + "'";
        return s;
    }
    if (key == "pointer_accel") {
        double v = 0;
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
        if (ec != std::errc() || end != value.data() + value.size() || !(v >= -1 && v <= 1))
            return "'input' pointer_accel wants a number from -1 to 1, not '" + value + "'";
        s.pointer_accel = v;
        return s;
    }
    if (key == "scroll_method") {
        static const std::map<std::string, InputSettings::ScrollMethod> methods = {
            {"none", InputSettings::ScrollMethod::none},
            {"two_finger", InputSettings::ScrollMethod::two_finger},
            {"edge", InputSettings::ScrollMethod::edge},
            {"on_button_down", InputSettings::ScrollMethod::on_button_down},
        };
        const auto it = methods.find(value);
        if (it == methods.end())
            return "'input' scroll_method wants none, two_finger, edge or on_button_down, not '" +
                   value + "'";
        s.scroll_method = it->second;
        return s;
    }
    return "'input' does not know '" + key +
           "' (tap, natural_scroll, dwt, left_handed, middle_emulation, accel_profile, "
           "pointer_accel, scroll_method)";
}

} // namespace bubbles
