#pragma once
// Whole frames waiting for the USART's FIFO (64 bytes on both ports, shorter
// than a result plus a heartbeat). A frame is queued entirely or not at all,
// so the receiver never sees a torn frame; pump() moves what the FIFO takes.
#include <cstddef>
#include <cstdint>

#include "hal/uart.hpp"

namespace detector {

class TxQueue {
 public:
  static constexpr size_t kCapacity = 512;  // ~44 ms of line time at 115200 baud

  // False (nothing queued) when the frame does not fit.
  bool push(const uint8_t* data, size_t n);
  void pump(hal::Uart& uart);
  size_t queued() const { return count_; }

 private:
  uint8_t buf_[kCapacity] = {};
  size_t head_ = 0;  // next byte to send
  size_t count_ = 0;
};

}  // namespace detector
