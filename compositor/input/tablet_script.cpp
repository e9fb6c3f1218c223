#include "tablet_script.hpp"

#include "compositor/input/inert_impls.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/server.hpp"
#include "compositor/util/event_time.hpp"
#include "compositor/util/timed_rows.hpp"

#include <cmath>

namespace bubbles {

TabletScript::TabletScript(Server& server)
    : server_(server)
    , player_(std::make_unique<ScriptPlayer<Row>>(server.loop, [this](std::span<const Row> rows) {
        for (const Row& r : rows) apply(r, event_time_msec());
    })) {
    wlr_input_device_init(&parts_.device, WLR_INPUT_DEVICE_TABLET_TOOL, &inert_device_impl,
                          "tablet-script", 0, 0);
    wlr_tablet_init(&parts_.tablet, &inert_tablet_impl);
    parts_.device.tablet = &parts_.tablet;
    parts_.tablet.name = parts_.name;
    parts_.pen.type = WLR_TABLET_TOOL_TYPE_PEN;
    parts_.pen.pressure = true;
    wl_signal_init(&parts_.pen.events.destroy);
    server_.seat->add_input(&parts_.device);
}

TabletScript::~TabletScript() {
    player_.reset();
    // The tool goes first: the seat's tablet-v2 tool follows it.
    wl_signal_emit(&parts_.pen.events.destroy, &parts_.pen);
    wlr_input_device_destroy(&parts_.device);
}

std::string TabletScript::play(const std::string& path) {
    std::vector<TimedRow> read;
    if (std::string error = read_timed_rows(path, "t_ms,x,y,near,tip,pressure", read);
        !error.empty())
        return error;
    std::vector<Row> rows;
    for (const TimedRow& r : read) {
        const auto& v = r.value;
        const auto where = path + ":" + std::to_string(r.line) + ": ";
        if (v[3] != 0 && v[3] != 1) return where + "near must be 0 or 1";
        if (v[4] != 0 && v[4] != 1) return where + "tip must be 0 or 1";
        if (v[4] == 1 && v[3] == 0) return where + "a pen that touches is near";
        if (!(v[5] >= 0 && v[5] <= 1)) return where + "pressure must be from 0 to 1";
        rows.push_back({v[0], {v[1], v[2]}, v[3] == 1, v[4] == 1, v[5]});
    }
    player_->play(std::move(rows));
    return "";
}

void TabletScript::apply(const Row& row, uint32_t time_msec) {
    const warp::Rect box = server_.table_box();
    const double x = (row.at.x() - box.x0) / box.width(), y = (row.at.y() - box.y0) / box.height();
    wlr_input_device* dev = &parts_.device;
    wlr_tablet_tool* pen = &parts_.pen;
    if (row.near && !near_) {
        wlr_event_tablet_tool_proximity in{dev, pen, time_msec, x, y, WLR_TABLET_TOOL_PROXIMITY_IN};
        wl_signal_emit(&parts_.tablet.events.proximity, &in);
    }
    if (row.near) {
        wlr_event_tablet_tool_axis axis{};
        axis.device = dev;
        axis.tool = pen;
        axis.time_msec = time_msec;
        axis.updated_axes =
            WLR_TABLET_TOOL_AXIS_X | WLR_TABLET_TOOL_AXIS_Y | WLR_TABLET_TOOL_AXIS_PRESSURE;
        axis.x = x;
        axis.y = y;
        axis.pressure = row.pressure;
        wl_signal_emit(&parts_.tablet.events.axis, &axis);
    }
    if (row.tip != tip_) {
        wlr_event_tablet_tool_tip tip{
            dev, pen, time_msec, x, y, row.tip ? WLR_TABLET_TOOL_TIP_DOWN : WLR_TABLET_TOOL_TIP_UP};
        wl_signal_emit(&parts_.tablet.events.tip, &tip);
    }
    if (!row.near && near_) {
        wlr_event_tablet_tool_proximity out{dev, pen, time_msec,
                                            x,   y,   WLR_TABLET_TOOL_PROXIMITY_OUT};
        wl_signal_emit(&parts_.tablet.events.proximity, &out);
    }
    near_ = row.near;
    tip_ = row.tip;
}

} // namespace bubbles
