// The interfaces of the privileged globals (security/privileged_globals): the ones that see
// or drive the whole session. A plain header, so that the tests check the same list.
#pragma once

#include <array>
#include <string_view>

namespace bubbles {

inline constexpr std::array<std::string_view, 13> privileged_interfaces = {
    "zbubbles_control_v1",
    "zwlr_screencopy_manager_v1",
    "zwlr_export_dmabuf_manager_v1",
    "zwlr_data_control_manager_v1",
    "zwp_virtual_keyboard_manager_v1",
    "zwlr_virtual_pointer_manager_v1",
    "zwlr_foreign_toplevel_manager_v1",
    "zwp_input_method_manager_v2",
    "zwlr_output_manager_v1",
    "zwlr_output_power_manager_v1",
    "zwlr_gamma_control_manager_v1",
    "zwlr_input_inhibit_manager_v1",
    "ext_session_lock_manager_v1",
};

} // namespace bubbles
