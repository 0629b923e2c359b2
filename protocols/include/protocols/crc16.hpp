#pragma once
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final XOR):
// catches every burst error of up to 16 bits, which covers what a UART
// corrupts (single bit flips, a lost or doubled byte shifts the frame and is
// caught by the length and the CRC together). Table-driven and constexpr so
// that golden CRCs can be static_asserted.
#include <array>
#include <cstddef>
#include <cstdint>

namespace protocols {

constexpr uint16_t kCrc16Init = 0xFFFFu;
constexpr uint16_t kCrc16Poly = 0x1021u;

namespace detail {
constexpr std::array<uint16_t, 256> make_crc16_table() {
  std::array<uint16_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    uint16_t crc = static_cast<uint16_t>(i << 8);
    for (int bit = 0; bit < 8; ++bit)
      crc = static_cast<uint16_t>((crc & 0x8000u) ? ((crc << 1) ^ kCrc16Poly) : (crc << 1));
    table[i] = crc;
  }
  return table;
}
inline constexpr std::array<uint16_t, 256> kCrc16Table = make_crc16_table();
}  // namespace detail

constexpr uint16_t crc16_update(uint16_t crc, uint8_t byte) {
  return static_cast<uint16_t>((crc << 8) ^ detail::kCrc16Table[((crc >> 8) ^ byte) & 0xFFu]);
}

constexpr uint16_t crc16(const uint8_t* data, size_t n, uint16_t crc = kCrc16Init) {
  for (size_t i = 0; i < n; ++i) crc = crc16_update(crc, data[i]);
  return crc;
}

namespace detail {
constexpr uint16_t crc16_check_value() {
  const uint8_t check[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  return crc16(check, sizeof check);
}
}  // namespace detail
static_assert(detail::crc16_check_value() == 0x29B1u, "CRC-16/CCITT-FALSE check value");

}  // namespace protocols
