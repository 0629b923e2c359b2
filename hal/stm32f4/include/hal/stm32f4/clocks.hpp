#pragma once
// The clock tree after reset: HSE 8 MHz -> PLL -> 168 MHz, APB1 42 MHz,
// APB2 84 MHz. Every wait on an RCC flag is bounded; when the HSE or the PLL
// never becomes ready (a board without a crystal, or QEMU, which has no RCC
// model) the port tries the PLL from the HSI and else stays on the 16 MHz HSI,
// and counts each failure in ClockFaults.
#include <cstdint>

namespace hal::stm32f4 {

enum class ClockSource : uint8_t { pll_from_hse, pll_from_hsi, hsi };

struct ClockTree {
  ClockSource source = ClockSource::hsi;
  uint32_t sysclk_hz = 16'000'000u;
  uint32_t hclk_hz = 16'000'000u;
  uint32_t pclk1_hz = 16'000'000u;
  uint32_t pclk2_hz = 16'000'000u;
  uint32_t tim_apb1_hz = 16'000'000u;  // TIM2..7, 12..14
  uint32_t tim_apb2_hz = 16'000'000u;  // TIM1, TIM8..11
};

struct ClockFaults {
  uint32_t hse_timeouts = 0;     // HSERDY never set
  uint32_t pll_timeouts = 0;     // PLLRDY never set
  uint32_t switch_timeouts = 0;  // SWS never showed the PLL
};

// Runs once, before SysTick and any peripheral.
ClockTree bring_up_clocks(ClockFaults& faults);

const char* to_string(ClockSource s);

}  // namespace hal::stm32f4
