#pragma once
// The host's monotonic wall clock, for free-running mode and for the wall
// bounds on waits (never for simulated time in lockstep).
#include <cstdint>

namespace hal::host {

uint64_t wall_now_ns();
// Returns early once a stop was requested (a signal interrupted the sleep).
void wall_sleep_until_ns(uint64_t t_ns);

// Free-running mode has no Shutdown message: SIGTERM or SIGINT asks the
// firmware to stop (request_stop, from the handler main() installs), and
// running() turns false, as Shutdown makes it in lockstep.
void request_stop();
bool stop_requested();

}  // namespace hal::host
