#include "rig/device/baud.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace rig::device {
namespace {

TEST(Baud, StandardRatesAreSupported) {
  for (const uint32_t b : {9600u, 19200u, 38400u, 57600u, 115200u, 230400u, 460800u, 921600u})
    EXPECT_TRUE(is_supported_baud(b)) << b;
}

TEST(Baud, NonStandardRatesAreRefused) {
  for (const uint32_t b : {0u, 11520u, 115201u, 100000u, 1000000u, 4800u}) EXPECT_FALSE(is_supported_baud(b)) << b;
}

TEST(Baud, ProbeTriesTheLinkRateFirstAndOnlySupportedRates) {
  const auto order = probe_bauds();
  ASSERT_FALSE(order.empty());
  EXPECT_EQ(order[0], 115200u);
  for (const uint32_t b : order) EXPECT_TRUE(is_supported_baud(b)) << b;
  EXPECT_NE(std::find(order.begin(), order.end(), 9600u), order.end());
}

}  // namespace
}  // namespace rig::device
