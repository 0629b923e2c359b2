#pragma once
// Time as firmware sees it. On the board: SysTick/TIM2 since reset. On the
// host in lockstep: the rig's simulated time, advanced only by the rig's
// grants; in free-running mode: CLOCK_MONOTONIC since start.
//
// Rule for firmware: main loops are paced by sleep_until_us(). On the host a
// busy-wait on now_us() never advances time in lockstep (time moves only when
// the firmware waits), so a firmware that spins instead of sleeping hangs and
// the rig names it.
#include <cstdint>

namespace hal {

using TimeUs = uint64_t;  // microseconds since firmware start

class Clock {
 public:
  virtual ~Clock() = default;
  virtual TimeUs now_us() const = 0;
  // Returns at the first instant >= t_us (immediately if already past).
  virtual void sleep_until_us(TimeUs t_us) = 0;
};

// A free-running counter for measuring code (DWT->CYCCNT on the board).
// On the host it counts whatever the port defines (documented there); values
// are for reporting, never for control decisions.
class CycleCounter {
 public:
  virtual ~CycleCounter() = default;
  virtual uint32_t cycles() const = 0;
  virtual uint32_t cycles_per_second() const = 0;
};

}  // namespace hal
