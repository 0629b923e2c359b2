#include "rig/links/uart_framing.hpp"

namespace rig::links {

std::vector<uint8_t> wire_bits(uint8_t byte, const UartFraming& framing) {
  std::vector<uint8_t> bits;
  bits.reserve(framing.bits_per_char());
  bits.push_back(0);  // start
  unsigned ones = 0;
  for (unsigned i = 0; i < framing.data_bits; ++i) {
    const uint8_t bit = (byte >> i) & 1u;
    ones += bit;
    bits.push_back(bit);
  }
  if (framing.parity == Parity::even) bits.push_back(static_cast<uint8_t>(ones & 1u));
  if (framing.parity == Parity::odd) bits.push_back(static_cast<uint8_t>((ones & 1u) ^ 1u));
  for (unsigned i = 0; i < framing.stop_bits; ++i) bits.push_back(1);
  return bits;
}

}  // namespace rig::links
