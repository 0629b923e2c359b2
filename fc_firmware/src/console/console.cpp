#include "fc/console/console.hpp"

namespace fc::console {

LineWriter& LineWriter::text(const char* s) {
  while (s != nullptr && *s != '\0' && n_ < kMax) buf_[n_++] = *s++;
  return *this;
}

LineWriter& LineWriter::number(int64_t v) {
  char tmp[24];
  size_t k = 0;
  const bool neg = v < 0;
  uint64_t u = neg ? static_cast<uint64_t>(-(v + 1)) + 1u : static_cast<uint64_t>(v);
  do { tmp[k++] = static_cast<char>('0' + u % 10u); u /= 10u; } while (u != 0 && k < sizeof tmp);
  if (neg && n_ < kMax) buf_[n_++] = '-';
  while (k > 0 && n_ < kMax) buf_[n_++] = tmp[--k];
  return *this;
}

LineWriter& LineWriter::hex16(uint16_t v) {
  text("0x");
  for (int shift = 12; shift >= 0; shift -= 4) {
    const uint32_t d = (static_cast<uint32_t>(v) >> shift) & 0xFu;
    if (n_ < kMax) buf_[n_++] = static_cast<char>(d < 10 ? '0' + d : 'a' + d - 10);
  }
  return *this;
}

LineWriter& LineWriter::decimal(float v, int decimals) {
  if (!(v == v)) return text("nan");
  int64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const bool neg = v < 0.0f;
  const double mag = neg ? -static_cast<double>(v) : static_cast<double>(v);
  const auto scaled = static_cast<int64_t>(mag * static_cast<double>(scale) + 0.5);
  if (neg && scaled != 0) text("-");
  number(scaled / scale);
  if (decimals > 0) {
    text(".");
    int64_t frac = scaled % scale;
    for (int64_t d = scale / 10; d > 0; d /= 10) {
      const char digit[2] = {static_cast<char>('0' + frac / d), '\0'};
      text(digit);
      frac %= d;
    }
  }
  return *this;
}

bool LineWriter::send(hal::Uart* uart) {
  buf_[n_++] = '\n';
  const bool fits = uart != nullptr && kQueue - count_ >= n_;
  if (fits) {
    for (size_t i = 0; i < n_; ++i) queue_[(head_ + count_ + i) % kQueue] = static_cast<uint8_t>(buf_[i]);
    count_ += n_;
    flush(uart);
  } else {
    ++dropped_;
  }
  n_ = 0;
  return fits;
}

void LineWriter::flush(hal::Uart* uart) {
  if (uart == nullptr) return;
  while (count_ > 0) {
    size_t chunk = kQueue - head_;  // contiguous part
    if (chunk > count_) chunk = count_;
    const size_t room = uart->tx_free();
    if (chunk > room) chunk = room;
    if (chunk == 0) return;
    const size_t taken = uart->write(queue_ + head_, chunk);
    head_ = (head_ + taken) % kQueue;
    count_ -= taken;
    if (taken < chunk) return;
  }
}

}  // namespace fc::console
