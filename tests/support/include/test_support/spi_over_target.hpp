#pragma once
// A hal::SpiMaster whose chip selects lead to emulators::bus::SpiTarget
// objects, and a hal::Gpio whose pins are either plain latches (LEDs) or
// wired to a target's input or output pin (nRF24L01 CE in, IRQ out).
#include <array>
#include <cstdint>

#include "emulators/bus/targets.hpp"
#include "hal/gpio.hpp"
#include "hal/spi.hpp"
#include "test_support/sim_clock.hpp"

namespace test_support {

class SpiOverTargets final : public hal::SpiMaster {
 public:
  static constexpr size_t kMaxCs = 4;
  SpiOverTargets(SimClock& clock, uint32_t clock_hz = 8000000) : clock_(clock), clock_hz_(clock_hz) {}
  void attach(uint8_t cs, emulators::bus::SpiTarget& target) { targets_.at(cs) = &target; }

  hal::Status transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) override;
  uint32_t clock_hz() const override { return clock_hz_; }

 private:
  SimClock& clock_;
  uint32_t clock_hz_;
  std::array<emulators::bus::SpiTarget*, kMaxCs> targets_{};
};

class WiredGpio final : public hal::Gpio {
 public:
  explicit WiredGpio(SimClock& clock) : clock_(clock) {}
  // pin drives target input `target_pin` (firmware writes, device reads)
  void wire_output(hal::Pin pin, emulators::bus::SpiTarget& target, uint8_t target_pin);
  // pin reads target output `target_pin` (device drives, firmware reads)
  void wire_input(hal::Pin pin, emulators::bus::SpiTarget& target, uint8_t target_pin);

  void write(hal::Pin pin, bool high) override;
  bool read(hal::Pin pin) const override;

 private:
  struct Wire {
    emulators::bus::SpiTarget* target = nullptr;
    uint8_t target_pin = 0;
    bool is_input = false;
  };
  static constexpr size_t kPins = static_cast<size_t>(hal::Pin::count);
  SimClock& clock_;
  std::array<Wire, kPins> wires_{};
  std::array<bool, kPins> latch_{};
};

}  // namespace test_support
