#pragma once
// tanh and exp for the model's normalisation (eq. 10), the same to the last
// bit on every IEEE-754 target.
//
// Why: the C library's tanhf and expf are not correctly rounded, and each
// library rounds its own way: newlib's tanhf (the board image) and glibc's
// (the host build) gave kappa values one ulp apart on da.avi frame 24, so
// the board's results differed from the host's. These use only +, -, *, /
// and exact scaling by powers of two in double, which IEEE-754 defines bit
// for bit (with -ffp-contract=off, which the project sets, no fused
// multiply-add changes a rounding), then round once to float. The double
// result is within a few 1e-16 of the true value, so the float is the
// correctly rounded one except within that distance of a rounding edge.
// On the M4 the double arithmetic is libgcc's soft-float: a few thousand
// cycles per call, once per frame.
#include <cmath>

namespace lgmd::portable {

// e^y in double for |y| <= 700: y = k ln2 + r with |r| <= ln2 / 2, then
// Taylor to r^14 (the next term is below 2e-17 of the sum).
inline double exp_double(double y) {
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 to 32 bits: k * kLn2Hi is exact
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kInvLn2 = 1.44269504088896338700e+00;
  const double kd = y * kInvLn2;
  const int k = static_cast<int>(kd >= 0.0 ? kd + 0.5 : kd - 0.5);
  const double r = (y - k * kLn2Hi) - k * kLn2Lo;
  double p = 1.0;
  for (int n = 14; n >= 1; --n) p = 1.0 + p * r / n;
  return std::ldexp(p, k);  // exact: a power-of-two scaling of a normal result
}

inline float exp(float y) {
  if (y > 88.8f) return HUGE_VALF;  // beyond FLT_MAX
  if (y < -104.0f) return 0.0f;     // below the smallest subnormal
  return static_cast<float>(exp_double(static_cast<double>(y)));
}

inline float tanh(float x) {
  const double a = std::fabs(static_cast<double>(x));
  double t;
  if (a < 0.01) {
    // Odd series: the first omitted term, 62 a^9 / 2835, is below 2e-20 of a.
    const double a2 = a * a;
    t = a * (1.0 - a2 * (1.0 / 3.0 - a2 * (2.0 / 15.0 - a2 * (17.0 / 315.0))));
  } else if (a > 10.0) {
    t = 1.0;  // 1 - tanh(10) = 4e-9, below half a float ulp of 1
  } else {
    const double e = exp_double(2.0 * a);
    t = (e - 1.0) / (e + 1.0);  // e - 1 >= 0.02: no cancellation beyond 1e-14 relative
  }
  return static_cast<float>(x < 0.0f ? -t : t);
}

}  // namespace lgmd::portable
