#include "hal/stm32f4/gpio_pins.hpp"

#include "hal/stm32f4/cpu.hpp"
#include "hal/stm32f4/regs/rcc.hpp"

namespace hal::stm32f4 {

void enable_gpio_port_clock(uint8_t port) {
  volatile uint32_t& en = reg(rcc::kBase, rcc::Reg::AHB1ENR);
  en = en | (rcc::ahb1enr::GPIOA << port);
  const uint32_t settle = en;  // a read-back gives the clock its two cycles (RM0090 6.3.10)
  (void)settle;
}

void configure_pin(config::PinId pin, gpio::Mode mode, gpio::Pull pull, gpio::Speed speed,
                   bool open_drain) {
  enable_gpio_port_clock(pin.port);
  const uintptr_t base = gpio::port_base(pin.port);
  const unsigned two = 2u * pin.pin;
  cpu::IrqLock lock;  // ports are shared between drivers
  modify(reg(base, gpio::Reg::MODER), field_mask(two, 2), field(static_cast<uint32_t>(mode), two, 2));
  modify(reg(base, gpio::Reg::OTYPER), bit(pin.pin), open_drain ? bit(pin.pin) : 0u);
  modify(reg(base, gpio::Reg::OSPEEDR), field_mask(two, 2), field(static_cast<uint32_t>(speed), two, 2));
  modify(reg(base, gpio::Reg::PUPDR), field_mask(two, 2), field(static_cast<uint32_t>(pull), two, 2));
}

void configure_alternate(config::PinId pin, uint8_t af, gpio::Pull pull, bool open_drain) {
  const uintptr_t base = gpio::port_base(pin.port);
  const unsigned four = 4u * (pin.pin % 8u);
  {
    enable_gpio_port_clock(pin.port);
    cpu::IrqLock lock;
    volatile uint32_t& afr = reg(base, pin.pin < 8 ? gpio::Reg::AFRL : gpio::Reg::AFRH);
    modify(afr, field_mask(four, 4), field(af, four, 4));
  }
  configure_pin(pin, gpio::Mode::alternate, pull, gpio::Speed::very_high, open_drain);
}

void write_pin(config::PinId pin, bool high) {
  // BSRR sets (low half) or resets (high half) atomically: no lock needed.
  reg(gpio::port_base(pin.port), gpio::Reg::BSRR) = high ? bit(pin.pin) : bit(pin.pin + 16u);
}

bool read_pin(config::PinId pin) {
  return (reg(gpio::port_base(pin.port), gpio::Reg::IDR) & bit(pin.pin)) != 0;
}

void GpioPins::init() {
  for (const config::GpioPin& p : config::kGpio) {
    if (p.output) {
      write_pin(p.id, false);
      configure_pin(p.id, gpio::Mode::output, gpio::Pull::none, gpio::Speed::low);
    } else {
      configure_pin(p.id, gpio::Mode::input, gpio::Pull::up, gpio::Speed::low);
    }
  }
}

void GpioPins::write(hal::Pin pin, bool high) {
  const auto i = static_cast<uint8_t>(pin);
  if (i >= sizeof(config::kGpio) / sizeof(config::kGpio[0]) || !config::kGpio[i].output) {
    ++bad_pins_;
    return;
  }
  write_pin(config::kGpio[i].id, high);
}

bool GpioPins::read(hal::Pin pin) const {
  const auto i = static_cast<uint8_t>(pin);
  if (i >= sizeof(config::kGpio) / sizeof(config::kGpio[0])) return false;
  return read_pin(config::kGpio[i].id);
}

}  // namespace hal::stm32f4
