#pragma once
// hal::Clock from SysTick: a 1 kHz interrupt counts milliseconds and the
// down-counter gives the fraction, so now_us() resolves one core cycle's
// worth of microseconds.
//
// sleep_until_us() sleeps in WFI up to the last SysTick at or before t_us
// (woken by that tick or any other interrupt), and busy-waits the rest,
// less than a tick, so it returns at the same first instant >= t_us as a
// pure busy-wait, to within the SysTick handler's few cycles. The core draws less, and the STM32F407 emulator skips a
// sleeping core to its next event instead of running the wait loop (the
// firmwares idle most of each cycle there). Idle::spin busy-waits
// throughout: under QEMU with -icount, WFI lets the wall clock leak into
// virtual time, and the QEMU smoke test relies on identical readings run
// to run. A debugger on SWD may lose a core in WFI unless DBGMCU_CR.DBG_SLEEP
// is set (not done here: the emulator does not model DBGMCU).
#include <cstdint>

#include "hal/clock.hpp"

namespace hal::stm32f4 {

class SysTickClock final : public hal::Clock {
 public:
  enum class Idle : uint8_t { wait_for_interrupt, spin };

  // core_hz: the clock SysTick counts (CLKSOURCE = processor clock).
  void start(uint32_t core_hz, uint32_t tick_hz);
  void on_tick() { ms_ = ms_ + 1; }

  hal::TimeUs now_us() const override;
  void sleep_until_us(hal::TimeUs t_us) override;

  // Core cycles since start(), from the same counter (the fallback for a
  // core without DWT CYCCNT, such as QEMU's Cortex-M4).
  uint64_t cycles() const;
  uint32_t core_hz() const { return core_hz_; }
  void set_idle(Idle idle) { idle_ = idle; }

 private:
  // Milliseconds and the down-counter read as one consistent pair.
  void sample(uint64_t& ticks, uint32_t& elapsed_in_tick) const;

  volatile uint64_t ms_ = 0;  // written only by on_tick() (the SysTick handler)
  uint32_t reload_ = 0;
  uint32_t core_hz_ = 0;
  uint32_t us_per_tick_ = 1000;
  Idle idle_ = Idle::wait_for_interrupt;
};

}  // namespace hal::stm32f4
