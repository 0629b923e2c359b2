#pragma once
// A receiver whose baud differs from the sender's, sampling the sender's
// waveform as a UART does: it waits for a falling edge, samples the start bit
// and each following bit at the middle of its own bit time, and checks the
// first stop bit. Too slow a receiver finds its stop sample in the next
// start bit (a framing error) and then hunts for an edge inside the next
// character (garbled characters until it resynchronises on idle); too fast
// a receiver samples data bits early. Only the mid-bit sample counts (no 16x
// majority vote), and edges are found exactly, not at the oversampling clock.
#include <cstdint>
#include <vector>

#include "rig/links/uart_framing.hpp"

namespace rig::links {

struct SampledChar {
  uint8_t value = 0;           // data bits as sampled
  bool framing_error = false;  // first stop bit sampled low
  bool parity_error = false;   // parity bit sampled differs from the sampled data's (parity framing only)
  double end_bits = 0.0;       // end of the character as the receiver counts it,
                               // in sender bit times from the waveform's start
};

// Decodes `bits` (sender bits, one per sender bit time, the line idle before
// and after) at a receiver bit time of `rx_bit_in_tx_bits` sender bit times
// (1 / (1 + mismatch), in (0.5, 2)).
std::vector<SampledChar> sample_waveform(const std::vector<uint8_t>& bits,
                                         double rx_bit_in_tx_bits, const UartFraming& framing);

}  // namespace rig::links
