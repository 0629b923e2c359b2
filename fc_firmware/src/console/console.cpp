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

bool LineWriter::send(hal::Uart* uart) {
  buf_[n_++] = '\n';
  bool ok = false;
  if (uart != nullptr && uart->tx_free() >= n_) {
    ok = uart->write(reinterpret_cast<const uint8_t*>(buf_), n_) == n_;
  }
  if (!ok) ++dropped_;
  n_ = 0;
  return ok;
}

}  // namespace fc::console
