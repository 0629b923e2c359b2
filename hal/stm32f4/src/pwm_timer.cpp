#include "hal/stm32f4/pwm_timer.hpp"

#include "hal/stm32f4/board_config.hpp"
#include "hal/stm32f4/gpio_pins.hpp"
#include "hal/stm32f4/regs/memory_map.hpp"
#include "hal/stm32f4/regs/rcc.hpp"
#include "hal/stm32f4/regs/tim.hpp"
#include "hal/stm32f4/timing.hpp"

namespace hal::stm32f4 {

using tim::Reg;
constexpr uintptr_t kBase = memory_map::kTim1;

hal::Status Tim1Pwm::configure(uint32_t frame_rate_hz) {
  const timing::PwmTiming t = timing::pwm_timing(timer_clk_hz_, frame_rate_hz);
  if (!t.ok) return hal::Status::bad_arg;
  volatile uint32_t& en = reg(rcc::kBase, rcc::Reg::APB2ENR);
  en = en | rcc::apb2enr::TIM1;
  period_us_ = t.period_us;
  reg(kBase, Reg::CR1) = 0;
  reg(kBase, Reg::PSC) = t.psc;
  reg(kBase, Reg::ARR) = t.arr;
  uint32_t ccmr1 = 0, ccmr2 = 0, ccer = 0;
  for (uint8_t c = 0; c < kChannels; ++c) {
    (c < 2 ? ccmr1 : ccmr2) |= tim::ccmr_oc_pwm1_preload(c);
    ccer |= tim::ccer_enable(c);
    if (pulse_us_[c] == 0) pulse_us_[c] = config::kPwmIdlePulseUs;
    if (pulse_us_[c] > t.arr) pulse_us_[c] = static_cast<uint16_t>(t.arr);
    reg(kBase, Reg::CCR1, 4u * c) = pulse_us_[c];
  }
  reg(kBase, Reg::CCMR1) = ccmr1;
  reg(kBase, Reg::CCMR2) = ccmr2;
  reg(kBase, Reg::CCER) = ccer;
  reg(kBase, Reg::BDTR) = tim::bdtr::MOE;  // advanced timer: outputs need MOE
  reg(kBase, Reg::EGR) = tim::egr::UG;     // load PSC/ARR/CCR shadows now
  reg(kBase, Reg::CR1) = tim::cr1::ARPE | tim::cr1::CEN;
  for (const config::PinId& pin : config::kPwmPins) configure_alternate(pin, config::kPwmAf);
  return hal::Status::ok;
}

void Tim1Pwm::set_pulse_us(uint8_t channel, uint16_t pulse_us) {
  if (channel >= kChannels) {
    ++bad_channels_;
    return;
  }
  if (period_us_ != 0 && pulse_us >= period_us_) {
    pulse_us = static_cast<uint16_t>(period_us_ - 1);
    ++clamped_;
  }
  pulse_us_[channel] = pulse_us;
  if (period_us_ != 0) reg(kBase, Reg::CCR1, 4u * channel) = pulse_us;
}

uint16_t Tim1Pwm::pulse_us(uint8_t channel) const {
  return channel < kChannels ? pulse_us_[channel] : 0;
}

}  // namespace hal::stm32f4
