#pragma once
// Stand-ins for peripherals a board did not wire (hal::Board returns
// nullptr): every operation fails with Status::closed, so the drivers on
// top report their device absent instead of the firmware crashing.
#include "hal/gpio.hpp"
#include "hal/i2c.hpp"
#include "hal/spi.hpp"

namespace fc::drivers {

class NullI2c final : public hal::I2cMaster {
 public:
  hal::Status transfer(uint8_t, const uint8_t*, size_t, uint8_t*, size_t, uint32_t) override {
    return hal::Status::closed;
  }
  uint32_t clock_hz() const override { return 0; }
};

class NullSpi final : public hal::SpiMaster {
 public:
  hal::Status transfer(uint8_t, const uint8_t*, uint8_t*, size_t) override { return hal::Status::closed; }
  uint32_t clock_hz() const override { return 0; }
};

class NullGpio final : public hal::Gpio {
 public:
  void write(hal::Pin, bool) override {}
  bool read(hal::Pin) const override { return false; }
};

}  // namespace fc::drivers
