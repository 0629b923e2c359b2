#include "test_support/fake_uart.hpp"

namespace test_support {

void FakeUart::inject(const uint8_t* data, size_t n, hal::TimeUs at_us) {
  for (size_t i = 0; i < n; ++i) pending_.push_back({data[i], at_us});
}

size_t FakeUart::tx_free() const {
  const hal::TimeUs now = clock_.now_us();
  if (tx_idle_at_us_ <= now) return tx_fifo_bytes_;
  const hal::TimeUs byte_us = 10000000u / baud_;
  const size_t unsent = static_cast<size_t>((tx_idle_at_us_ - now + byte_us - 1) / byte_us);
  return unsent >= tx_fifo_bytes_ ? 0 : tx_fifo_bytes_ - unsent;
}

size_t FakeUart::write(const uint8_t* data, size_t n) {
  const size_t room = tx_free();
  if (n > room) n = room;
  const hal::TimeUs byte_us = 10000000u / baud_;
  const hal::TimeUs now = clock_.now_us();
  if (tx_idle_at_us_ < now) tx_idle_at_us_ = now;
  tx_idle_at_us_ += byte_us * n;
  tx_.insert(tx_.end(), data, data + n);
  stats_.tx_bytes += static_cast<uint32_t>(n);
  return n;
}

size_t FakeUart::read(uint8_t* data, size_t n) {
  // A receive buffer of rx_capacity_: bytes that arrived while it was full are
  // lost (overrun), as on a USART whose reader fell behind.
  size_t arrived = 0;
  while (arrived < pending_.size() && pending_[arrived].at_us <= clock_.now_us()) ++arrived;
  while (arrived > rx_capacity_) {
    pending_.pop_front();
    --arrived;
    ++stats_.rx_overruns;
  }
  size_t count = 0;
  while (count < n && count < arrived) {
    data[count++] = pending_.front().byte;
    pending_.pop_front();
  }
  stats_.rx_bytes += static_cast<uint32_t>(count);
  return count;
}

}  // namespace test_support
