#pragma once
// The host's monotonic wall clock, for free-running mode and for the wall
// bounds on waits (never for simulated time in lockstep).
#include <cstdint>

namespace hal::host {

uint64_t wall_now_ns();
void wall_sleep_until_ns(uint64_t t_ns);

}  // namespace hal::host
