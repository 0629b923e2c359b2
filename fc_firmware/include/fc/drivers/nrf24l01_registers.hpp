#pragma once
// nRF24L01 commands and registers as the driver uses them (Nordic nRF24L01
// Product Specification v2.0, 8.3.1 and 9.1).
#include <cstdint>

namespace fc::drivers::nrf24l01 {

enum class Command : uint8_t {
  r_register = 0x00,
  w_register = 0x20,
  w_tx_payload = 0xA0,
  flush_tx = 0xE1,
  nop = 0xFF,
};

enum class Reg : uint8_t {
  config = 0x00, en_aa = 0x01, en_rxaddr = 0x02, setup_aw = 0x03, setup_retr = 0x04,
  rf_ch = 0x05, rf_setup = 0x06, status = 0x07, observe_tx = 0x08,
  rx_addr_p0 = 0x0A, tx_addr = 0x10, rx_pw_p0 = 0x11, fifo_status = 0x17,
};
static_assert(sizeof(Command) == 1 && sizeof(Reg) == 1, "one-byte commands and addresses");

constexpr uint8_t kPwrUp = 0x02, kCrco = 0x04, kEnCrc = 0x08, kMaskRxDr = 0x40;
constexpr uint8_t kTxFull = 0x01, kMaxRt = 0x10, kTxDs = 0x20;
constexpr uint32_t kPowerOnResetUs = 100000;  // PS 6.1.7 / state diagram: power on reset
constexpr uint32_t kPowerUpUs = 1500;         // Tpd2stby
constexpr uint8_t kPayloadSize = 32;

}  // namespace fc::drivers::nrf24l01
