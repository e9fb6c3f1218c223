#include "inert_impls.hpp"

namespace bubbles {

const wlr_input_device_impl inert_device_impl = {.destroy = [](wlr_input_device*) {}};
const wlr_pointer_impl inert_pointer_impl = {.destroy = [](wlr_pointer*) {}};
const wlr_touch_impl inert_touch_impl = {.destroy = [](wlr_touch*) {}};
const wlr_tablet_impl inert_tablet_impl = {.destroy = [](wlr_tablet*) {}};

} // namespace bubbles
