#pragma once
// hal::SpiMaster on an SPI peripheral: polled full duplex, 8-bit frames,
// mode 0 (the nRF24L01 and MPU6000 family), chip selects as GPIO outputs held
// low for the whole transfer. Each byte has a bounded wait.
#include <cstddef>
#include <cstdint>

#include "hal/spi.hpp"
#include "hal/stm32f4/board_config.hpp"

namespace hal::stm32f4 {

struct SpiStats {
  uint32_t transfers = 0;
  uint32_t bytes = 0;
  uint32_t timeouts = 0;
  uint32_t overruns = 0;
};

class SpiMasterPort final : public hal::SpiMaster {
 public:
  explicit SpiMasterPort(uintptr_t base) : base_(base) {}
  hal::Status init(const config::SpiPins& pins, uint32_t pclk_hz);

  hal::Status transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) override;
  uint32_t clock_hz() const override { return sck_hz_; }
  SpiStats stats() const { return stats_; }

 private:
  bool wait_sr(uint32_t mask, bool set);

  uintptr_t base_;
  config::SpiPins pins_{};
  uint32_t sck_hz_ = 0;
  bool ready_ = false;
  SpiStats stats_;
};

}  // namespace hal::stm32f4
