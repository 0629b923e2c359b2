#pragma once
// Advanced/general-purpose timer registers (RM0090 17.4 for TIM1/TIM8, 18.4 for
// TIM2..TIM5: same offsets; RCR and BDTR exist only on TIM1/TIM8).
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::tim {

enum class Reg : uint32_t {
  CR1 = 0x00, CR2 = 0x04, SMCR = 0x08, DIER = 0x0C, SR = 0x10, EGR = 0x14, CCMR1 = 0x18,
  CCMR2 = 0x1C, CCER = 0x20, CNT = 0x24, PSC = 0x28, ARR = 0x2C, RCR = 0x30, CCR1 = 0x34,
  CCR2 = 0x38, CCR3 = 0x3C, CCR4 = 0x40, BDTR = 0x44, DCR = 0x48, DMAR = 0x4C,
};
static_assert(offset_of(Reg::DMAR) == 0x4C, "TIM1 map ends at 0x50");
static_assert(offset_of(Reg::CCR4) - offset_of(Reg::CCR1) == 12, "CCRn are consecutive words");

namespace cr1 {
constexpr uint32_t CEN = bit(0), ARPE = bit(7);
}
namespace egr {
constexpr uint32_t UG = bit(0);
}
// Output compare mode for channel c (0..3) in CCMR1 (c = 0, 1) / CCMR2 (c = 2, 3).
constexpr uint32_t kOcModePwm1 = 6;
constexpr unsigned ccmr_shift(uint8_t channel) { return (channel % 2u) * 8u; }
constexpr uint32_t ccmr_oc_pwm1_preload(uint8_t channel) {
  return (field(kOcModePwm1, 4, 3) | bit(3)) << ccmr_shift(channel);
}
constexpr uint32_t ccmr_channel_mask(uint8_t channel) { return 0xFFu << ccmr_shift(channel); }
constexpr uint32_t ccer_enable(uint8_t channel) { return bit(4u * channel); }
namespace bdtr {
constexpr uint32_t MOE = bit(15);
}

}  // namespace hal::stm32f4::tim
