#pragma once
// The byte-level face of an SPI device, for a master that clocks words one
// at a time and frames a transaction with a chip select (an emulated MCU's
// SPI peripheral plus a GPIO output), where SpiTarget::transfer() needs the
// whole transaction at once: select() at the chip select's falling edge,
// exchange() once per byte in wire order, deselect() at its rising edge.
// transfer(now, ...) must equal select(now), exchange() of each byte at now,
// deselect(now), so that a device behaves the same on both faces.
#include <cstdint>

#include "emulators/bus/targets.hpp"

namespace emulators::bus {

class SpiStreamTarget : public SpiTarget {
 public:
  // Chip select low at now_us: a new transaction starts.
  virtual void select(TimeUs now_us) = 0;
  // One byte of the transaction: MOSI in, the MISO byte the device shifted
  // out for it; now_us is the time the byte's last bit ended.
  virtual uint8_t exchange(uint8_t mosi, TimeUs now_us) = 0;
  // Chip select high at now_us: the transaction ends (what it wrote takes
  // effect here).
  virtual void deselect(TimeUs now_us) = 0;
  // An output pin's level at now_us, the device run up to then (an IRQ line
  // the MCU samples when it reads its input register).
  virtual bool output_pin_at(uint8_t pin, TimeUs now_us) {
    (void)now_us;
    return output_pin(pin);
  }
};

}  // namespace emulators::bus
