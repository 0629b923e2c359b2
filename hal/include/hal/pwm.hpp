#pragma once
// ESC outputs: one timer, up to 8 channels, pulse width in microseconds at a
// fixed frame rate (e.g. 400 Hz for standard PWM ESCs: 1000 us idle/off,
// 2000 us full throttle).
#include <cstdint>

#include "hal/status.hpp"

namespace hal {

class PwmOut {
 public:
  virtual ~PwmOut() = default;
  virtual Status configure(uint32_t frame_rate_hz) = 0;
  virtual uint8_t channels() const = 0;
  virtual void set_pulse_us(uint8_t channel, uint16_t pulse_us) = 0;
  virtual uint16_t pulse_us(uint8_t channel) const = 0;
};

}  // namespace hal
