#pragma once
// A GPIO port (RM0090 section 8): MODER, OTYPER, OSPEEDR, PUPDR, IDR, ODR,
// BSRR, AFRL/AFRH. IDR shows ODR on output pins and the far side's levels
// (or the pull resistor) on input pins; every change of an output pin's
// level is reported to the far side with its time. An input pin may instead
// be sampled from the far side at the time IDR is read (a device's output
// whose level changes with the device's own time, such as an IRQ line), and
// listeners are told of every write that changed a pin's mode or output
// level, so a far side can tell a pin driven low from one not driven at all
// (a chip select the port has not yet made an output). Not modelled: LCKR
// (the lock sequence), open-drain contention, analog mode's effect on IDR
// and the alternate functions' signals (peripheral models carry those).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/rcc.hpp"
#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace gpio {
constexpr uint32_t kPortABase = 0x40020000u;
constexpr uint32_t kStride = 0x400u;
constexpr int kPorts = 9;  // A..I
constexpr uint32_t MODER = 0x00, OTYPER = 0x04, OSPEEDR = 0x08, PUPDR = 0x0C, IDR = 0x10,
                   ODR = 0x14, BSRR = 0x18, LCKR = 0x1C, AFRL = 0x20, AFRH = 0x24;
}  // namespace gpio

struct PinEdge {
  int port;        // 0 = A
  int pin;         // 0..15
  bool level;
  uint64_t time_ps;
};

class GpioPort : public Peripheral {
 public:
  GpioPort(int port, const SimClock& clock, const Rcc& rcc);
  void reset();

  std::string_view name() const override { return name_; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  // Far side: drive an input pin (true = high) or release it to its pull.
  void drive_input(int pin, bool level);
  void release_input(int pin);
  // The level the port drives on each pin (bit n = pin n), output pins only.
  uint16_t output_levels() const;
  void on_edge(std::function<void(const PinEdge&)> cb) { on_edge_ = std::move(cb); }
  // The level of input pin `pin` comes from `level(now_ps)` at every IDR
  // read (an empty function ends that); drive_input() does not apply to it.
  void sample_input(int pin, std::function<bool(uint64_t now_ps)> level);
  // Called (in the order added) after every write that changed MODER's
  // output pins or ODR, with the time of the write.
  void on_pins_changed(std::function<void(uint64_t now_ps)> cb) { on_pins_changed_.push_back(std::move(cb)); }
  // Bit n set: pin n is in general-purpose output mode.
  uint16_t output_mask() const;
  uint16_t odr() const { return static_cast<uint16_t>(regs_.at(gpio::ODR)); }
  int port() const { return port_; }

 private:
  uint32_t idr() const;
  void set_odr(uint32_t odr);
  void set_moder(uint32_t moder);

  int port_;
  std::string name_;
  const SimClock& clock_;
  const Rcc& rcc_;
  RegisterBank regs_;
  uint16_t driven_mask_ = 0;    // pins the far side drives
  uint16_t driven_levels_ = 0;
  std::function<void(const PinEdge&)> on_edge_;
  std::array<std::function<bool(uint64_t)>, 16> sampled_;
  std::vector<std::function<void(uint64_t)>> on_pins_changed_;
};

}  // namespace emulators::stm32f4
