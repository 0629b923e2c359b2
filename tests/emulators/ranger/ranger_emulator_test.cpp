#include "emulators/ranger/srf02_emulator.hpp"

#include <gtest/gtest.h>

namespace {

using emulators::bus::Reply;
using emulators::ranger::Srf02Emulator;

Reply command(Srf02Emulator& e, uint64_t t, uint8_t cmd) {
  const uint8_t tx[2] = {0x00, cmd};
  return e.transfer(t, tx, 2, nullptr, 0);
}

uint16_t range(Srf02Emulator& e, uint64_t t) {
  const uint8_t reg = 2;
  uint8_t rx[2] = {};
  EXPECT_EQ(e.transfer(t, &reg, 1, rx, 2), Reply::ack);
  return static_cast<uint16_t>(rx[0] << 8 | rx[1]);
}

TEST(Srf02Emulator, SilentWhileRangingThenAnswersInTheCommandedUnit) {
  Srf02Emulator e(1);
  e.params().noise_sd_m = 0.0;
  e.set_range_m(1.0);
  ASSERT_EQ(command(e, 0, 0x51), Reply::ack);
  const uint8_t reg = 0;
  uint8_t v = 0;
  EXPECT_EQ(e.transfer(64000, &reg, 1, &v, 1), Reply::nack_address);  // still ranging
  EXPECT_EQ(range(e, 65000), 100);                                   // cm
  ASSERT_EQ(command(e, 70000, 0x50), Reply::ack);
  EXPECT_EQ(range(e, 140000), 39);                                   // inches
  ASSERT_EQ(command(e, 140000, 0x52), Reply::ack);
  EXPECT_EQ(range(e, 210000), 5831);                                 // microseconds of echo
}

TEST(Srf02Emulator, IdentityRegisterAndLimits) {
  Srf02Emulator e(1);
  e.params().noise_sd_m = 0.0;
  const uint8_t reg = 1;
  uint8_t v = 0;
  e.transfer(0, &reg, 1, &v, 1);
  EXPECT_EQ(v, 0x80);
  e.set_range_m(0.05);  // closer than it can measure
  command(e, 0, 0x51);
  EXPECT_EQ(range(e, 70000), 16);
  e.set_range_m(7.0);  // no echo
  command(e, 70000, 0x51);
  EXPECT_EQ(range(e, 140000), 0);
}

TEST(Srf02Emulator, UnmodelledCommandsAreRefused) {
  Srf02Emulator e(1);
  EXPECT_EQ(command(e, 0, 0xA0), Reply::nack_data);
}

}  // namespace
