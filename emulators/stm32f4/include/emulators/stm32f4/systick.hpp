#pragma once
// SysTick (ARMv7-M ARM B3.3, PM0214 4.5): a 24-bit down-counter clocked by
// the processor clock (CLKSOURCE = 1) or by HCLK/8, the STM32F4's external
// reference (CLKSOURCE = 0). The counter is computed from the cycle count
// on demand; the machine asks for the next time it reaches zero.
#include <cstdint>
#include <string>

#include "emulators/stm32f4/nvic.hpp"
#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace systick {
constexpr uint32_t CTRL = 0x0, LOAD = 0x4, VAL = 0x8, CALIB = 0xC;
constexpr uint32_t kEnable = 1u << 0, kTickInt = 1u << 1, kClkSourceCpu = 1u << 2,
                   kCountFlag = 1u << 16;
constexpr uint32_t kMax = 0x00FFFFFFu;
constexpr uint32_t kExternalDivider = 8;  // STM32F4: external clock = HCLK / 8 (RM0090 7.2)
}  // namespace systick

class SysTick {
 public:
  SysTick(const SimClock& clock, Nvic& nvic) : clock_(clock), nvic_(nvic) {}
  void reset();

  // Offsets 0x0..0xC of the SysTick block (word access).
  bool read(uint32_t offset, uint32_t& value, std::string& why);
  bool write(uint32_t offset, uint32_t value, std::string& why);

  // Processes the zero crossings up to the current cycle: COUNTFLAG and,
  // with TICKINT, the SysTick exception.
  void advance();
  // Cycle of the next zero crossing, or kNever.
  uint64_t next_event_cycle() const;

  uint32_t current_value() const;

 private:
  uint64_t ticks_at(uint64_t cycle) const;
  uint64_t crossings(uint64_t ticks_since_anchor) const;  // zero crossings in (0, t]
  void reanchor(uint32_t value);
  bool running() const { return (ctrl_ & systick::kEnable) != 0; }

  const SimClock& clock_;
  Nvic& nvic_;
  uint32_t ctrl_ = 0;
  uint32_t load_ = 0;
  bool countflag_ = false;
  uint64_t anchor_tick_ = 0;   // tick at which the counter held anchor_value_
  uint32_t anchor_value_ = 0;
  uint64_t seen_crossings_ = 0;  // crossings since the anchor already processed
};

}  // namespace emulators::stm32f4
