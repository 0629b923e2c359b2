#pragma once
// nRF24L01 SPI commands and registers (Nordic nRF24L01 Product
// Specification v2.0, sections 8.3.1 and 9.1). The emulator's own copy.
#include <cstdint>

namespace emulators::nrf24l01 {

enum class Command : uint8_t {
  r_register = 0x00,   // 000A AAAA
  w_register = 0x20,   // 001A AAAA
  r_rx_payload = 0x61,
  w_tx_payload = 0xA0,
  flush_tx = 0xE1,
  flush_rx = 0xE2,
  reuse_tx_pl = 0xE3,
  nop = 0xFF,
};

enum class Reg : uint8_t {
  config = 0x00, en_aa = 0x01, en_rxaddr = 0x02, setup_aw = 0x03, setup_retr = 0x04,
  rf_ch = 0x05, rf_setup = 0x06, status = 0x07, observe_tx = 0x08, cd = 0x09,
  rx_addr_p0 = 0x0A, rx_addr_p1 = 0x0B, rx_addr_p2 = 0x0C, rx_addr_p3 = 0x0D,
  rx_addr_p4 = 0x0E, rx_addr_p5 = 0x0F, tx_addr = 0x10, rx_pw_p0 = 0x11,
  rx_pw_p5 = 0x16, fifo_status = 0x17,
};
static_assert(sizeof(Command) == 1 && sizeof(Reg) == 1, "one-byte commands and addresses");

// CONFIG bits
constexpr uint8_t kPrimRx = 0x01, kPwrUp = 0x02, kCrco = 0x04, kEnCrc = 0x08;
constexpr uint8_t kMaskMaxRt = 0x10, kMaskTxDs = 0x20, kMaskRxDr = 0x40;
// STATUS bits
constexpr uint8_t kTxFull = 0x01, kMaxRt = 0x10, kTxDs = 0x20, kRxDr = 0x40;
// FIFO_STATUS bits
constexpr uint8_t kFifoRxEmpty = 0x01, kFifoTxEmpty = 0x10, kFifoTxFull = 0x20;

constexpr uint8_t kPinCe = 0;   // SpiTarget input pin numbers
constexpr uint8_t kPinIrq = 0;  // SpiTarget output pin numbers (active low)

}  // namespace emulators::nrf24l01
