#include "detector/tx_queue.hpp"

namespace detector {

bool TxQueue::push(const uint8_t* data, size_t n) {
  if (n > kCapacity - count_) return false;
  for (size_t i = 0; i < n; ++i) buf_[(head_ + count_ + i) % kCapacity] = data[i];
  count_ += n;
  return true;
}

void TxQueue::pump(hal::Uart& uart) {
  while (count_ > 0) {
    const size_t contiguous = (head_ + count_ <= kCapacity) ? count_ : kCapacity - head_;
    const size_t taken = uart.write(buf_ + head_, contiguous);
    if (taken == 0) return;
    head_ = (head_ + taken) % kCapacity;
    count_ -= taken;
  }
}

}  // namespace detector
