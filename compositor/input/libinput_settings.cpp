#include "libinput_settings.hpp"

namespace bubbles {

std::string input_kind(wlr_input_device* device) {
    if (device->type == WLR_INPUT_DEVICE_TOUCH) return "touch";
    if (device->type != WLR_INPUT_DEVICE_POINTER) return {};
    // As sway tells them: a pointer that can tap is a touchpad.
    if (wlr_input_device_is_libinput(device) &&
        libinput_device_config_tap_get_finger_count(wlr_libinput_get_device_handle(device)) > 0)
        return "touchpad";
    return "pointer";
}

void apply_input_settings(wlr_input_device* device, const std::vector<InputSettings>& lines) {
    if (!wlr_input_device_is_libinput(device)) return;
    libinput_device* d = wlr_libinput_get_device_handle(device);
    const InputSettings s = settings_for(lines, input_kind(device), device->name);
    const auto report = [device](const char* what, libinput_config_status status) {
        if (status != LIBINPUT_CONFIG_STATUS_SUCCESS)
            wlr_log(WLR_ERROR, "input %s: %s: %s", device->name, what,
                    libinput_config_status_to_str(status));
    };
    if (s.tap)
        report("tap", libinput_device_config_tap_set_enabled(
                          d, *s.tap ? LIBINPUT_CONFIG_TAP_ENABLED : LIBINPUT_CONFIG_TAP_DISABLED));
    if (s.natural_scroll)
        report("natural_scroll",
               libinput_device_config_scroll_set_natural_scroll_enabled(d, *s.natural_scroll));
    if (s.disable_while_typing)
        report("dwt", libinput_device_config_dwt_set_enabled(
                          d, *s.disable_while_typing ? LIBINPUT_CONFIG_DWT_ENABLED
                                                     : LIBINPUT_CONFIG_DWT_DISABLED));
    if (s.left_handed)
        report("left_handed", libinput_device_config_left_handed_set(d, *s.left_handed));
    if (s.middle_emulation)
        report("middle_emulation",
               libinput_device_config_middle_emulation_set_enabled(
                   d, *s.middle_emulation ? LIBINPUT_CONFIG_MIDDLE_EMULATION_ENABLED
                                          : LIBINPUT_CONFIG_MIDDLE_EMULATION_DISABLED));
    if (s.accel_profile)
        report("accel_profile", libinput_device_config_accel_set_profile(
                                    d, *s.accel_profile == InputSettings::AccelProfile::flat
                                           ? LIBINPUT_CONFIG_ACCEL_PROFILE_FLAT
                                           : LIBINPUT_CONFIG_ACCEL_PROFILE_ADAPTIVE));
    if (s.pointer_accel)
        report("pointer_accel", libinput_device_config_accel_set_speed(d, *s.pointer_accel));
    if (s.scroll_method) {
        libinput_config_scroll_method m = LIBINPUT_CONFIG_SCROLL_NO_SCROLL;
        switch (*s.scroll_method) {
        case InputSettings::ScrollMethod::none:
            m = LIBINPUT_CONFIG_SCROLL_NO_SCROLL;
            break;
        case InputSettings::ScrollMethod::two_finger:
            m = LIBINPUT_CONFIG_SCROLL_2FG;
            break;
        case InputSettings::ScrollMethod::edge:
            m = LIBINPUT_CONFIG_SCROLL_EDGE;
            break;
        case InputSettings::ScrollMethod::on_button_down:
            m = LIBINPUT_CONFIG_SCROLL_ON_BUTTON_DOWN;
            break;
        }
        report("scroll_method", libinput_device_config_scroll_set_method(d, m));
    }
}

} // namespace bubbles
