#pragma once
// Digital pins the firmware drives or reads (nRF24L01 CE and IRQ, LEDs).
#include <cstdint>

namespace hal {

enum class Pin : uint8_t {
  radio_ce = 0,
  radio_irq,
  led_status,
  led_fault,
  count,
};

class Gpio {
 public:
  virtual ~Gpio() = default;
  virtual void write(Pin pin, bool high) = 0;
  virtual bool read(Pin pin) const = 0;
};

}  // namespace hal
