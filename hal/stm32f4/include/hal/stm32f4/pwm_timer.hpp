#pragma once
// hal::PwmOut on TIM1 channels 1..4 (the ESCs): the counter ticks at 1 MHz,
// so a compare register holds the pulse width in microseconds and ARR the
// frame period (2500 us at 400 Hz). Compare values are preloaded: a new pulse
// takes effect at the next frame, never mid-pulse.
#include <cstdint>

#include "hal/pwm.hpp"

namespace hal::stm32f4 {

class Tim1Pwm final : public hal::PwmOut {
 public:
  static constexpr uint8_t kChannels = 4;

  // timer_clk_hz: TIM1's kernel clock (2 x PCLK2 when APB2 is divided).
  void attach(uint32_t timer_clk_hz) { timer_clk_hz_ = timer_clk_hz; }

  hal::Status configure(uint32_t frame_rate_hz) override;
  uint8_t channels() const override { return kChannels; }
  void set_pulse_us(uint8_t channel, uint16_t pulse_us) override;
  uint16_t pulse_us(uint8_t channel) const override;

  uint32_t period_us() const { return period_us_; }
  uint32_t clamped_count() const { return clamped_; }   // pulses cut to the period
  uint32_t bad_channel_count() const { return bad_channels_; }

 private:
  uint32_t timer_clk_hz_ = 0;
  uint32_t period_us_ = 0;
  uint16_t pulse_us_[kChannels] = {};
  uint32_t clamped_ = 0;
  uint32_t bad_channels_ = 0;
};

}  // namespace hal::stm32f4
