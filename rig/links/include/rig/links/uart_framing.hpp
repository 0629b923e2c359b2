#pragma once
// How one character is framed on the wire, and how long it lasts. 8N1 (one
// start bit, 8 data bits, no parity, one stop bit) is 10 bit-times per byte.
#include <cstdint>
#include <string>
#include <vector>

#include "rig/links/sim_time.hpp"

namespace rig::links {

enum class Parity : uint8_t { none, even, odd };

struct UartFraming {
  uint8_t data_bits = 8;  // 5..8; a byte's bits above data_bits are not sent
  Parity parity = Parity::none;
  uint8_t stop_bits = 1;  // 1 or 2

  constexpr unsigned bits_per_char() const {
    return 1u + data_bits + (parity == Parity::none ? 0u : 1u) + stop_bits;
  }
  constexpr uint8_t data_mask() const {
    return static_cast<uint8_t>((1u << data_bits) - 1u);
  }
};

// The character's bits in wire order (start, data LSB first, parity, stop):
// 0 = space (low), 1 = mark (idle, high).
std::vector<uint8_t> wire_bits(uint8_t byte, const UartFraming& framing);

// Nanoseconds that `bits` bit-times take at `baud`, rounded up, computed
// without overflow or drift however many bits a burst has held (a burst's
// k-th byte ends at burst start + duration_ns(k * bits_per_char), never from
// summed rounded byte times).
constexpr TimeNs duration_ns(uint64_t bits, uint32_t baud) {
  const uint64_t whole_s = bits / baud;
  const uint64_t rest = bits % baud;
  return whole_s * kNsPerSecond + (rest * kNsPerSecond + baud - 1) / baud;
}

}  // namespace rig::links
