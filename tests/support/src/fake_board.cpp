#include "test_support/fake_board.hpp"

namespace test_support {

hal::Status FakePwm::configure(uint32_t frame_rate_hz) {
  if (frame_rate_hz == 0 || frame_rate_hz > 500) return hal::Status::bad_arg;  // PWM ESCs: <= 490 Hz
  frame_rate_hz_ = frame_rate_hz;
  return hal::Status::ok;
}

void FakePwm::set_pulse_us(uint8_t channel, uint16_t pulse_us) {
  if (channel < kChannels) pulse_us_[channel] = pulse_us;
}

uint16_t FakePwm::pulse_us(uint8_t channel) const {
  return channel < kChannels ? pulse_us_[channel] : 0;
}

}  // namespace test_support
