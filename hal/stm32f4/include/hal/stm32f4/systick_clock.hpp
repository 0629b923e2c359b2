#pragma once
// hal::Clock from SysTick: a 1 kHz interrupt counts milliseconds and the
// down-counter gives the fraction, so now_us() resolves one core cycle's
// worth of microseconds. sleep_until_us() busy-waits (no WFI): under QEMU
// with -icount, WFI lets the wall clock leak into virtual time, and the
// smoke test relies on identical readings run to run.
#include <cstdint>

#include "hal/clock.hpp"

namespace hal::stm32f4 {

class SysTickClock final : public hal::Clock {
 public:
  // core_hz: the clock SysTick counts (CLKSOURCE = processor clock).
  void start(uint32_t core_hz, uint32_t tick_hz);
  void on_tick() { ms_ = ms_ + 1; }

  hal::TimeUs now_us() const override;
  void sleep_until_us(hal::TimeUs t_us) override;

  // Core cycles since start(), from the same counter (the fallback for a
  // core without DWT CYCCNT, such as QEMU's Cortex-M4).
  uint64_t cycles() const;
  uint32_t core_hz() const { return core_hz_; }

 private:
  // Milliseconds and the down-counter read as one consistent pair.
  void sample(uint64_t& ticks, uint32_t& elapsed_in_tick) const;

  volatile uint64_t ms_ = 0;  // written only by on_tick() (the SysTick handler)
  uint32_t reload_ = 0;
  uint32_t core_hz_ = 0;
  uint32_t us_per_tick_ = 1000;
};

}  // namespace hal::stm32f4
