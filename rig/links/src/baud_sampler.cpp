#include "rig/links/baud_sampler.hpp"

#include <cmath>

namespace rig::links {

namespace {

uint8_t level_at(const std::vector<uint8_t>& bits, double position) {
  if (position < 0.0) return 1;
  const auto index = static_cast<size_t>(std::floor(position));
  return index < bits.size() ? bits[index] : uint8_t{1};
}

// The first sender bit boundary after `after` where the line falls from 1 to 0.
bool next_falling_edge(const std::vector<uint8_t>& bits, double after, size_t& edge) {
  size_t i = after < 0.0 ? 0 : static_cast<size_t>(std::floor(after)) + 1;
  for (; i < bits.size(); ++i) {
    const uint8_t before = i == 0 ? uint8_t{1} : bits[i - 1];
    if (before == 1 && bits[i] == 0) {
      edge = i;
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<SampledChar> sample_waveform(const std::vector<uint8_t>& bits,
                                         double rx_bit_in_tx_bits, const UartFraming& framing) {
  std::vector<SampledChar> out;
  const double r = rx_bit_in_tx_bits;
  const unsigned parity_bits = framing.parity == Parity::none ? 0u : 1u;
  const unsigned first_stop = 1u + framing.data_bits + parity_bits;
  double hunt_after = -1.0;
  size_t edge = 0;
  while (next_falling_edge(bits, hunt_after, edge)) {
    const double e = static_cast<double>(edge);
    if (level_at(bits, e + 0.5 * r) != 0) {  // a glitch, not a start bit
      hunt_after = e + 0.5 * r;
      continue;
    }
    SampledChar c;
    for (unsigned k = 0; k < framing.data_bits; ++k)
      c.value |= static_cast<uint8_t>(level_at(bits, e + (1.0 + k + 0.5) * r) << k);
    if (parity_bits != 0) {
      const unsigned ones = static_cast<unsigned>(__builtin_popcount(c.value)) +
                            level_at(bits, e + (1.0 + framing.data_bits + 0.5) * r);
      c.parity_error = (ones & 1u) != (framing.parity == Parity::odd ? 1u : 0u);
    }
    const double stop_sample = e + (first_stop + 0.5) * r;
    c.framing_error = level_at(bits, stop_sample) == 0;
    c.end_bits = e + framing.bits_per_char() * r;
    out.push_back(c);
    hunt_after = stop_sample;
  }
  return out;
}

}  // namespace rig::links
