#include "wall_clock.hpp"

#include <cerrno>
#include <csignal>
#include <ctime>

namespace hal::host {

namespace {
volatile sig_atomic_t g_stop = 0;
}  // namespace

void request_stop() { g_stop = 1; }
bool stop_requested() { return g_stop != 0; }

uint64_t wall_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000000ull + static_cast<uint64_t>(ts.tv_nsec);
}

void wall_sleep_until_ns(uint64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1000000000ull);
  ts.tv_nsec = static_cast<long>(t_ns % 1000000000ull);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !stop_requested()) {
  }
}

}  // namespace hal::host
