#pragma once
// nRF24L01 driver, transmit only (telemetry to the ground station).
//
// init(): waits out the power-on reset, configures CRC (2 bytes), address
// width 5, channel, 1 Mbps / 0 dBm, auto-acknowledge on pipe 0 with
// RX_ADDR_P0 = TX_ADDR (PS 7.4, so the ACK is heard), 3 retries 500 us apart,
// masks RX_DR, flushes the TX FIFO, clears the flags, powers up, waits
// Tpd2stby, then holds CE high: in PTX with CE high every payload written
// goes out at once (standby-II when the FIFO is empty). Every register is
// read back; a chip that keeps nothing (MISO stuck high or low) is absent.
//
// send(): one NOP to read STATUS, account for what finished since the last
// call (TX_DS -> delivered, MAX_RT -> lost: flush, clear), then write the
// payload. Never waits for the air. A TX FIFO that never drains counts as
// stuck and the radio as lost after kStuckSends sends.
#include <cstddef>
#include <cstdint>

#include "fc/drivers/device_health.hpp"
#include "fc/drivers/nrf24l01_registers.hpp"
#include "hal/clock.hpp"
#include "hal/gpio.hpp"
#include "hal/spi.hpp"

namespace fc::drivers {

struct RadioStats {
  uint32_t queued = 0;       // payloads written to the TX FIFO
  uint32_t delivered = 0;    // TX_DS seen (ACK received)
  uint32_t lost = 0;         // MAX_RT seen: retries exhausted, payload dropped
  uint32_t fifo_full = 0;    // send() found no room: payload dropped
};

class Nrf24l01 {
 public:
  struct Config {
    uint8_t channel = 76;                                       // 2476 MHz
    uint8_t address[5] = {0xE7, 0xE7, 0xE7, 0xE7, 0xE7};        // reset default, LSByte first
  };
  static constexpr uint16_t kStuckSends = 10;

  Nrf24l01(hal::SpiMaster& spi, uint8_t cs, hal::Gpio& gpio, hal::Pin ce)
      : spi_(spi), cs_(cs), gpio_(gpio), ce_(ce) {}

  DeviceState init(hal::Clock& clock, const Config& config);
  DeviceState init(hal::Clock& clock) { return init(clock, Config{}); }
  // n <= 32; shorter payloads are padded with zeros to the static width.
  bool send(const uint8_t* payload, size_t n);

  const DeviceHealth& health() const { return health_; }
  const RadioStats& stats() const { return stats_; }

 private:
  hal::Status command(uint8_t cmd, const uint8_t* data, uint8_t* out, size_t n, uint8_t& status);
  bool write_reg(nrf24l01::Reg reg, const uint8_t* data, size_t n);
  bool read_reg(nrf24l01::Reg reg, uint8_t* out, size_t n);
  bool write_checked(nrf24l01::Reg reg, uint8_t value);

  hal::SpiMaster& spi_;
  uint8_t cs_;
  hal::Gpio& gpio_;
  hal::Pin ce_;
  DeviceHealth health_{};
  RadioStats stats_{};
  uint16_t sends_without_progress_ = 0;
};

}  // namespace fc::drivers
