#include "test_support/fake_uart.hpp"

namespace test_support {

void FakeUart::inject(const uint8_t* data, size_t n, hal::TimeUs at_us) {
  for (size_t i = 0; i < n; ++i) pending_.push_back({data[i], at_us});
}

size_t FakeUart::write(const uint8_t* data, size_t n) {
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
