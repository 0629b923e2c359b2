#pragma once
// Pin configuration (mode, alternate function, pull, speed) and hal::Gpio on
// the pins of config::kGpio.
#include <cstdint>

#include "hal/gpio.hpp"
#include "hal/stm32f4/board_config.hpp"
#include "hal/stm32f4/regs/gpio.hpp"

namespace hal::stm32f4 {

void enable_gpio_port_clock(uint8_t port);
void configure_pin(config::PinId pin, gpio::Mode mode, gpio::Pull pull = gpio::Pull::none,
                   gpio::Speed speed = gpio::Speed::high, bool open_drain = false);
void configure_alternate(config::PinId pin, uint8_t af, gpio::Pull pull = gpio::Pull::none,
                         bool open_drain = false);
void write_pin(config::PinId pin, bool high);
bool read_pin(config::PinId pin);

class GpioPins final : public hal::Gpio {
 public:
  void init();
  void write(hal::Pin pin, bool high) override;
  bool read(hal::Pin pin) const override;
  uint32_t bad_pin_count() const { return bad_pins_; }

 private:
  uint32_t bad_pins_ = 0;  // calls with a Pin outside config::kGpio
};

}  // namespace hal::stm32f4
