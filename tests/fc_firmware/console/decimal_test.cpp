// The console's decimal parser (fc/console/decimal.hpp) against the host's
// strtof: the syntax it takes and refuses, and its rounding.
#include "fc/console/decimal.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

namespace {

using fc::console::DecimalStatus;
using fc::console::parse_decimal;

DecimalStatus parse(const std::string& s, float& out) { return parse_decimal(s.data(), s.size(), out); }

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

// strtof's answer, bit for bit, for text it accepts as a normal float or 0.
void expect_as_strtof(const std::string& s) {
  errno = 0;
  char* end = nullptr;
  const float want = std::strtof(s.c_str(), &end);
  ASSERT_EQ(*end, '\0') << s;
  ASSERT_EQ(errno, 0) << s;
  float got = -1.0f;
  ASSERT_EQ(parse(s, got), DecimalStatus::ok) << s;
  EXPECT_EQ(bits(got), bits(want)) << s << ": got " << got << ", strtof " << want;
}

TEST(ConsoleDecimal, TheStandardSyntaxIsRead) {
  for (const char* s : {"0", "-0", "+0", "1", "-1", "+2.5", "1.", ".5", "-.5", "0.000", "007", "1e-3", "2.5E2",
                        "1E+2", "-3.25e-1", "1e0", "0e99", "0.0e-999", "123456789", "0.1", "0.3", "3.14159265",
                        "340282346638528859811704183484516925440", "3.4028234e38", "1.17549435e-38",
                        "16777217", "8388608.5", "0.00000000000000000000000000000000000001175494350822287507968737",
                        "1.000000000000000000000000000000000000001", "99999999999999999999999999"})
    expect_as_strtof(s);
  float v = 0;
  ASSERT_EQ(parse("-0", v), DecimalStatus::ok);
  EXPECT_TRUE(std::signbit(v));
  ASSERT_EQ(parse("2.5E2", v), DecimalStatus::ok);
  EXPECT_EQ(v, 250.0f);
  ASSERT_EQ(parse("1e-3", v), DecimalStatus::ok);
  EXPECT_EQ(v, 0.001f);
}

TEST(ConsoleDecimal, AnythingElseIsRefusedAndOutLeftAlone) {
  for (const char* s : {"", "+", "-", ".", "-.", "e5", ".e5", "1e", "1e+", "1e-", "1.2.3", "1e5x", "1x", "--1",
                        "+-1", "1,5", "1 ", " 1", "nan", "NaN", "inf", "-inf", "infinity", "0x10", "0x1p3", "1e2.5",
                        "1d3", "١"}) {
    float v = 42.0f;
    EXPECT_EQ(parse(s, v), DecimalStatus::not_decimal) << "'" << s << "'";
    EXPECT_EQ(v, 42.0f) << s;
  }
  for (const char* s : {"3.4028236e38", "1e39", "-1e39", "1e100000000000", "123456789012345678901234567890e20"}) {
    float v = 42.0f;
    EXPECT_EQ(parse(s, v), DecimalStatus::out_of_range) << s;
    EXPECT_EQ(v, 42.0f) << s;
  }
  for (const char* s : {"1e-39", "-1e-45", "1e-100000000000", "1.1754942e-38"}) {
    float v = 42.0f;
    EXPECT_EQ(parse(s, v), DecimalStatus::too_small) << s;
    EXPECT_EQ(v, 42.0f) << s;
  }
}

// Every float printed to 9 significant digits reads back bit for bit, and
// random decimals of up to 12 digits round as strtof rounds them.
TEST(ConsoleDecimal, RoundsAsStrtofDoes) {
  std::mt19937_64 rng(20261222);
  char buf[64];
  int checked = 0;
  for (int k = 0; k < 200000; ++k) {
    const uint32_t b = static_cast<uint32_t>(rng()) & 0x7FFFFFFFu;
    const float f = std::bit_cast<float>(b);
    if (!std::isfinite(f) || (f != 0.0f && f < FLT_MIN)) continue;
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f));
    float got = 0;
    ASSERT_EQ(parse(buf, got), DecimalStatus::ok) << buf;
    ASSERT_EQ(bits(got), b) << buf;
    ++checked;
  }
  EXPECT_GT(checked, 100000);
  std::uniform_int_distribution<int> digits(1, 12), exponent(-45, 38);
  for (int k = 0; k < 200000; ++k) {
    std::string s = std::to_string(1 + rng() % 9);
    const int n = digits(rng);
    for (int d = 1; d < n; ++d) s += static_cast<char>('0' + rng() % 10);
    const int point = static_cast<int>(rng() % static_cast<uint64_t>(n + 1));
    s.insert(static_cast<size_t>(point), ".");
    s += "e" + std::to_string(exponent(rng));
    errno = 0;
    const double exact = std::strtod(s.c_str(), nullptr);
    if (std::fabs(exact) < static_cast<double>(FLT_MIN) || std::fabs(exact) > static_cast<double>(FLT_MAX)) continue;
    expect_as_strtof(s);
    if (HasFailure()) return;
  }
  // Halfway between two floats, to the digit (integers from 2^24 on): ties to even.
  for (int k = 0; k < 20000; ++k) {
    const float f = std::ldexp(1.0f + static_cast<float>(rng() % (1u << 23)) * 0x1p-23f, 24 + static_cast<int>(rng() % 36));
    const double mid = (static_cast<double>(f) + static_cast<double>(std::nextafter(f, 2.0f * f))) / 2.0;
    std::snprintf(buf, sizeof buf, "%.0f", mid);
    expect_as_strtof(buf);
    if (HasFailure()) return;
  }
}

}  // namespace
