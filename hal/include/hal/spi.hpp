#pragma once
// An SPI master with chip-select handled per transfer (CS low for the whole
// call, full duplex: rx[i] is clocked in while tx[i] is clocked out).
#include <cstddef>
#include <cstdint>

#include "hal/status.hpp"

namespace hal {

class SpiMaster {
 public:
  virtual ~SpiMaster() = default;
  // cs: board-defined chip-select index on this bus. tx or rx may be null
  // (send zeros / discard).
  virtual Status transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) = 0;
  virtual uint32_t clock_hz() const = 0;
};

}  // namespace hal
