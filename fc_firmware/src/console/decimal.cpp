#include "fc/console/decimal.hpp"

#include <bit>

namespace fc::console {
namespace {

constexpr int kMaxDigits = 19;          // 10^19 - 1 < 2^64
constexpr int32_t kExponentCap = 100000;  // far beyond any float; stops overflow of the count

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// value = mant * 2^bexp, with `sticky` when bits below mant were dropped.
struct Fixed {
  uint64_t mant = 0;
  int32_t bexp = 0;
  bool sticky = false;

  void normalise() {
    const int s = std::countl_zero(mant);
    mant <<= s;
    bexp -= s;
  }
  // * 10 = * 5 * 2: room for the factor 5 first (3 bits).
  void times_ten() {
    if (mant >= (uint64_t{1} << 61)) {
      sticky |= (mant & 7u) != 0;
      mant >>= 3;
      bexp += 3;
    }
    mant *= 5;
    bexp += 1;
    normalise();
  }
  // / 10 = / 5 / 2: long division by 5 that keeps 64 quotient bits.
  void over_ten() {
    normalise();
    const uint64_t hi = mant / 5;  // >= 2^63 / 5 > 2^60: at most 3 bits to fill
    const uint64_t r = mant % 5;
    const int s = std::countl_zero(hi);
    const uint64_t low = r << s;
    mant = (hi << s) | (low / 5);
    sticky |= (low % 5) != 0;
    bexp -= s + 1;
  }
};

}  // namespace

DecimalStatus parse_decimal(const char* s, size_t n, float& out) {
  size_t i = 0;
  bool negative = false;
  if (i < n && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';

  uint64_t m = 0;
  int sig = 0;          // significant digits in m
  int32_t exp10 = 0;    // value = m * 10^exp10 (before the written exponent)
  bool dropped = false; // nonzero digits beyond kMaxDigits
  bool any_digit = false;
  auto digit = [&](int d, bool fraction) {
    any_digit = true;
    if (sig < kMaxDigits) {
      m = m * 10 + static_cast<uint64_t>(d);
      if (m != 0) ++sig;
      if (fraction) --exp10;
    } else {
      dropped |= d != 0;
      if (!fraction) ++exp10;
    }
  };
  for (; i < n && is_digit(s[i]); ++i) digit(s[i] - '0', false);
  if (i < n && s[i] == '.') {
    for (++i; i < n && is_digit(s[i]); ++i) digit(s[i] - '0', true);
  }
  if (!any_digit) return DecimalStatus::not_decimal;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) exp_negative = s[i++] == '-';
    if (i >= n || !is_digit(s[i])) return DecimalStatus::not_decimal;
    int32_t e = 0;
    for (; i < n && is_digit(s[i]); ++i)
      if (e < kExponentCap) e = e * 10 + (s[i] - '0');
    exp10 += exp_negative ? -e : e;
  }
  if (i != n) return DecimalStatus::not_decimal;

  if (m == 0) {  // every digit 0 (dropped digits come only after a nonzero one)
    out = negative ? -0.0f : 0.0f;
    return DecimalStatus::ok;
  }
  // m in [1, 10^19): past these the value is surely outside the float range.
  if (exp10 > 39) return DecimalStatus::out_of_range;
  if (exp10 < -46 - kMaxDigits) return DecimalStatus::too_small;

  Fixed v;
  v.mant = m;
  v.sticky = dropped;
  for (; exp10 > 0; --exp10) v.times_ten();
  for (; exp10 < 0; ++exp10) v.over_ten();
  v.normalise();

  // 24 significant bits, to nearest, ties to even; value in [2^e2, 2^(e2+1)).
  int32_t e2 = v.bexp + 63;
  uint32_t top = static_cast<uint32_t>(v.mant >> 40);
  const uint64_t rest = v.mant & ((uint64_t{1} << 40) - 1);
  const uint64_t half = uint64_t{1} << 39;
  if (rest > half || (rest == half && (v.sticky || (top & 1u) != 0))) {
    if (++top == (1u << 24)) {
      top >>= 1;
      ++e2;
    }
  }
  if (e2 > 127) return DecimalStatus::out_of_range;
  if (e2 < -126) return DecimalStatus::too_small;
  const uint32_t bits = (negative ? 0x80000000u : 0u) | (static_cast<uint32_t>(e2 + 127) << 23) | (top & 0x7FFFFFu);
  out = std::bit_cast<float>(bits);
  return DecimalStatus::ok;
}

}  // namespace fc::console
