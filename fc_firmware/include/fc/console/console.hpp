#pragma once
// The debug console on USART3: short text lines for a human (boot report,
// phase and failsafe changes). Formatting without printf (newlib's printf
// family may allocate); a line that does not fit the USART's FIFO is
// dropped whole and counted, never blocks.
#include <cstddef>
#include <cstdint>

#include "hal/uart.hpp"

namespace fc::console {

class LineWriter {
 public:
  static constexpr size_t kMax = 120;
  LineWriter& text(const char* s);
  LineWriter& number(int64_t v);
  LineWriter& hex16(uint16_t v);
  // Sends the line (adds '\n'); false if the USART could not take it whole.
  bool send(hal::Uart* uart);
  uint32_t dropped() const { return dropped_; }

 private:
  char buf_[kMax + 1] = {};
  size_t n_ = 0;
  uint32_t dropped_ = 0;
};

}  // namespace fc::console
