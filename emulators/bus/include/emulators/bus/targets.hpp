#pragma once
// The wire face of a register-level device emulator: what an I2C or SPI
// target sees of a bus transaction. The rig's sensor-bus server (and, in unit
// tests, an in-process adapter) turns the FC's tunnelled transactions into
// these calls. An emulator's physical face (true rates, ranges, scenes in SI
// units) is its own class API, set by the rig from the Bullet state.
//
// Emulators never include firmware or HAL code; they meet firmware only at
// these bytes (docs/architecture.md, "Include rules").
#include <cstddef>
#include <cstdint>

namespace emulators::bus {

using TimeUs = uint64_t;  // the rig's simulated time

// What the target does with a transaction, as a bus analyser would see it.
enum class Reply : uint8_t {
  ack = 0,        // transaction completed; rx (if any) filled
  nack_address,   // no device answered the address (I2C)
  nack_data,      // device refused a data byte (I2C)
  stuck,          // device holds the bus / never answers (master times out)
};

class I2cTarget {
 public:
  virtual ~I2cTarget() = default;
  virtual uint8_t address7() const = 0;
  // One transaction: write tx[0..n_tx), then (repeated start) read n_rx bytes.
  virtual Reply transfer(TimeUs now_us, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                         size_t n_rx) = 0;
};

class SpiTarget {
 public:
  virtual ~SpiTarget() = default;
  // Full duplex with chip select held low for the whole call.
  virtual Reply transfer(TimeUs now_us, const uint8_t* tx, uint8_t* rx, size_t n) = 0;
  // Pins the device reads or drives (nRF24L01 CE in, IRQ out).
  virtual void set_input_pin(uint8_t pin, bool high, TimeUs now_us) { (void)pin; (void)high; (void)now_us; }
  virtual bool output_pin(uint8_t pin) const { (void)pin; return false; }
};

}  // namespace emulators::bus
