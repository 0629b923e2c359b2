#pragma once
// hal::CycleCounter from DWT CYCCNT. A core without a cycle counter (DWT_CTRL
// NOCYCCNT, or one that never counts, as in QEMU) falls back to the cycles
// derived from SysTick, and says so through present().
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/stm32f4/systick_clock.hpp"

namespace hal::stm32f4 {

class DwtCycleCounter final : public hal::CycleCounter {
 public:
  explicit DwtCycleCounter(const SysTickClock& fallback) : fallback_(fallback) {}
  // Returns false (and uses the fallback) when CYCCNT does not count.
  bool start(uint32_t core_hz);
  bool present() const { return present_; }

  uint32_t cycles() const override;
  uint32_t cycles_per_second() const override { return core_hz_; }

 private:
  const SysTickClock& fallback_;
  uint32_t core_hz_ = 0;
  bool present_ = false;
};

}  // namespace hal::stm32f4
