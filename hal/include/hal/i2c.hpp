#pragma once
// An I2C master (also used for the OV7670's SCCB, which is I2C without the
// ninth-bit ACK semantics on reads). One call is one bus transaction: a write
// of tx (may be empty) followed by a repeated-start read of rx (may be empty).
// On the host the port carries the transaction to a register-level emulator
// over the sensor bus (protocols/sensor_bus.hpp) and advances simulated time
// by the transaction's duration at the bus clock.
#include <cstddef>
#include <cstdint>

#include "hal/status.hpp"

namespace hal {

class I2cMaster {
 public:
  virtual ~I2cMaster() = default;
  virtual Status transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx,
                          uint8_t* rx, size_t n_rx, uint32_t timeout_us) = 0;
  virtual uint32_t clock_hz() const = 0;

  // Convenience for register devices.
  Status write_reg(uint8_t addr7, uint8_t reg, uint8_t value, uint32_t timeout_us) {
    const uint8_t tx[2] = {reg, value};
    return transfer(addr7, tx, 2, nullptr, 0, timeout_us);
  }
  Status read_regs(uint8_t addr7, uint8_t first_reg, uint8_t* out, size_t n,
                   uint32_t timeout_us) {
    return transfer(addr7, &first_reg, 1, out, n, timeout_us);
  }
};

}  // namespace hal
