#pragma once
// A hal::I2cMaster that hands each transaction to an emulators::bus::I2cBus
// at the clock's current time. Replies map as a real master sees them:
// address or data NACK -> Status::nack; a stuck bus -> Status::timeout after
// the caller's timeout has elapsed in simulated time (the master waited).
// Transactions that complete take no simulated time in-process.
#include <cstdint>

#include "emulators/bus/i2c_bus.hpp"
#include "hal/i2c.hpp"
#include "test_support/sim_clock.hpp"

namespace test_support {

class I2cOverBus final : public hal::I2cMaster {
 public:
  I2cOverBus(emulators::bus::I2cBus& bus, SimClock& clock, uint32_t clock_hz = 400000)
      : bus_(bus), clock_(clock), clock_hz_(clock_hz) {}

  hal::Status transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx, size_t n_rx,
                       uint32_t timeout_us) override;
  uint32_t clock_hz() const override { return clock_hz_; }
  uint64_t transactions() const { return transactions_; }

 private:
  emulators::bus::I2cBus& bus_;
  SimClock& clock_;
  uint32_t clock_hz_;
  uint64_t transactions_ = 0;
};

}  // namespace test_support
