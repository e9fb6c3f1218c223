// The time stamp of input events the compositor makes itself (scripted devices, lasers):
// milliseconds of the monotonic clock, as libinput stamps real ones, so that the two kinds
// order alike for clients.
#pragma once

#include <cstdint>
#include <ctime>

namespace bubbles {

inline uint32_t event_time_msec() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return uint32_t(uint64_t(t.tv_sec) * 1000 + uint64_t(t.tv_nsec) / 1000000);
}

} // namespace bubbles
