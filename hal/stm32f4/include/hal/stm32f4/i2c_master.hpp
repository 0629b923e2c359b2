#pragma once
// hal::I2cMaster on the STM32F4's I2C peripheral, polled, following the
// master transmitter/receiver sequences of RM0090 27.3.3 (including the
// one-, two- and N-byte read endings). Every wait has a deadline from the
// caller's timeout; a NACK is reported as Status::nack, and a timeout ends
// the transaction with a STOP, nine SCL pulses to free a target holding SDA
// low, and a software reset of the peripheral.
#include <cstddef>
#include <cstdint>

#include "hal/i2c.hpp"
#include "hal/stm32f4/board_config.hpp"
#include "hal/stm32f4/systick_clock.hpp"

namespace hal::stm32f4 {

struct I2cStats {
  uint32_t transfers = 0;
  uint32_t nacks = 0;
  uint32_t timeouts = 0;
  uint32_t bus_errors = 0;        // BERR: misplaced START/STOP
  uint32_t arbitration_lost = 0;  // ARLO
  uint32_t recoveries = 0;        // bus freed by SCL pulses + SWRST
};

class I2cMasterPort final : public hal::I2cMaster {
 public:
  I2cMasterPort(uintptr_t base, const SysTickClock& clock) : base_(base), clock_(clock) {}
  // The caller has enabled the peripheral clock; pins come from config.
  hal::Status init(const config::I2cPins& pins, uint32_t pclk1_hz);

  hal::Status transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx, size_t n_rx,
                       uint32_t timeout_us) override;
  uint32_t clock_hz() const override { return scl_hz_; }
  I2cStats stats() const { return stats_; }

 private:
  void program_timing();
  // Waits for all bits of `mask` in SR1; an error flag or the deadline ends it.
  hal::Status wait_sr1(uint32_t mask, hal::TimeUs deadline);
  hal::Status wait_cr1_clear(uint32_t mask, hal::TimeUs deadline);
  hal::Status start_and_address(uint8_t address_byte, hal::TimeUs deadline);
  hal::Status write_phase(const uint8_t* tx, size_t n, hal::TimeUs deadline);
  hal::Status read_phase(uint8_t* rx, size_t n, hal::TimeUs deadline);
  void clear_addr();
  hal::Status finish(hal::Status s);
  void recover_bus();

  uintptr_t base_;
  const SysTickClock& clock_;
  config::I2cPins pins_{};
  uint32_t pclk1_hz_ = 0;
  uint32_t scl_hz_ = 0;
  bool ready_ = false;
  I2cStats stats_;
};

}  // namespace hal::stm32f4
