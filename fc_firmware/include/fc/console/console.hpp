#pragma once
// The debug console on USART3: short text lines for a human (boot report,
// phase and failsafe changes, command replies). Formatting without printf
// (newlib's printf family may allocate). A finished line goes into a 1 KiB
// queue that flush() drains into the USART as fast as its FIFO (64 bytes on
// the host port) takes it; a line that does not fit the queue is dropped
// whole and counted. Nothing here ever waits.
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
  // v with `decimals` digits after the point, rounded (|v| < 2^63 / 10^decimals).
  LineWriter& decimal(float v, int decimals);
  static constexpr size_t kQueue = 1024;
  // Queues the line (adds '\n'); false (and counted) if the queue is full.
  bool send(hal::Uart* uart);
  // Moves queued bytes into the USART while it has room; call every cycle.
  void flush(hal::Uart* uart);
  uint32_t dropped() const { return dropped_; }
  size_t queued() const { return count_; }

 private:
  char buf_[kMax + 1] = {};
  size_t n_ = 0;
  uint8_t queue_[kQueue] = {};
  size_t head_ = 0;   // next byte to send
  size_t count_ = 0;
  uint32_t dropped_ = 0;
};

}  // namespace fc::console
