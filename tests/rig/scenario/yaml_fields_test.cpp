// parse_u64: decimal digits only, at most `max`, also when `max` is a
// single digit (a digit above it once wrapped max - d and passed).
#include "rig/scenario/yaml_fields.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

using rig::scenario::parse_u64;

TEST(ParseU64, TakesDigitsUpToMax) {
  uint64_t v = 0;
  EXPECT_TRUE(parse_u64("0", 2, v));
  EXPECT_EQ(v, 0u);
  EXPECT_TRUE(parse_u64("2", 2, v));
  EXPECT_EQ(v, 2u);
  EXPECT_TRUE(parse_u64("65535", 65535, v));
  EXPECT_EQ(v, 65535u);
  EXPECT_TRUE(parse_u64("18446744073709551615", UINT64_MAX, v));
  EXPECT_EQ(v, UINT64_MAX);
}

TEST(ParseU64, RefusesMoreThanMaxEvenForASingleDigitMax) {
  uint64_t v = 7;
  for (const char* text : {"3", "9", "10", "22"}) EXPECT_FALSE(parse_u64(text, 2, v)) << text;
  EXPECT_FALSE(parse_u64("65536", 65535, v));
  EXPECT_FALSE(parse_u64("18446744073709551616", UINT64_MAX, v));
  EXPECT_EQ(v, 7u) << "a refused text changed the output";
}

TEST(ParseU64, RefusesAnythingButDigits) {
  uint64_t v = 0;
  for (const char* text : {"", "-1", "+1", "1.0", " 1", "1 ", "0x10", "1e3"})
    EXPECT_FALSE(parse_u64(text, UINT64_MAX, v)) << "'" << text << "'";
}

}  // namespace
