// SRF02 ranger driver against its emulator, in-process.
#include "fc/drivers/srf02.hpp"

#include <gtest/gtest.h>

#include "emulators/bus/i2c_bus.hpp"
#include "emulators/ranger/srf02_emulator.hpp"
#include "test_support/i2c_over_bus.hpp"

namespace {

using emulators::ranger::Srf02Emulator;
using fc::drivers::DeviceState;
using fc::drivers::RangeSample;
using fc::drivers::Srf02;

struct Rig {
  test_support::SimClock clock;
  emulators::bus::I2cBus bus;
  Srf02Emulator ranger{3};
  test_support::I2cOverBus i2c{bus, clock};
  Srf02 driver{i2c, 0x70};
  Rig() { bus.attach(ranger); }
  // Calls update() at the 500 Hz loop rate for `ms`; returns how many ranges came.
  int run_ms(int ms, RangeSample& last) {
    int n = 0;
    for (int i = 0; i < ms / 2; ++i) {
      clock.advance_us(2000);
      n += driver.update(clock.now_us(), last) ? 1 : 0;
    }
    return n;
  }
};

TEST(Srf02Driver, RangesInCentimetresAtItsCycleRate) {
  Rig rig;
  rig.ranger.params().noise_sd_m = 0.0;
  rig.ranger.set_range_m(1.234);
  ASSERT_EQ(rig.driver.init(rig.clock.now_us()), DeviceState::ok);
  RangeSample s;
  const int n = rig.run_ms(1000, s);
  EXPECT_EQ(n, 14);  // one ranging every 70 ms
  EXPECT_NEAR(s.range_m, 1.23f, 1e-4f);
  // the driver never talked to the SRF02 while it was ranging
  EXPECT_EQ(rig.driver.health().nacks, 0u);
  EXPECT_EQ(rig.ranger.rangings(), 14u);
}

TEST(Srf02Driver, NoEchoIsInvalidDataNotARange) {
  Rig rig;
  rig.ranger.set_range_m(8.0);
  ASSERT_EQ(rig.driver.init(rig.clock.now_us()), DeviceState::ok);
  RangeSample s;
  EXPECT_EQ(rig.run_ms(500, s), 0);
  EXPECT_GE(rig.driver.health().invalid_data, 6u);
  EXPECT_EQ(rig.driver.health().state, DeviceState::ok);
}

TEST(Srf02Driver, WrongIdentity) {
  Rig rig;
  rig.ranger.faults().wrong_identity = true;
  EXPECT_EQ(rig.driver.init(rig.clock.now_us()), DeviceState::wrong_identity);
}

TEST(Srf02Driver, MissingIsAbsentAndNackInFlightIsLost) {
  Rig rig;
  rig.ranger.faults().no_answer = true;
  EXPECT_EQ(rig.driver.init(rig.clock.now_us()), DeviceState::absent);

  Rig live;
  ASSERT_EQ(live.driver.init(live.clock.now_us()), DeviceState::ok);
  live.ranger.faults().no_answer = true;
  RangeSample s;
  EXPECT_EQ(live.run_ms(2000, s), 0);
  EXPECT_EQ(live.driver.health().state, DeviceState::lost);
  EXPECT_GE(live.driver.health().nacks, static_cast<uint32_t>(Srf02::kLossLimit));
}

TEST(Srf02Driver, FrozenResultIsStuck) {
  Rig rig;
  rig.ranger.set_range_m(1.0);
  ASSERT_EQ(rig.driver.init(rig.clock.now_us()), DeviceState::ok);
  RangeSample s;
  EXPECT_GT(rig.run_ms(1000, s), 0);
  EXPECT_EQ(rig.driver.health().state, DeviceState::ok);  // noise: live readings differ
  rig.ranger.faults().frozen_data = true;
  rig.run_ms(3000, s);
  EXPECT_EQ(rig.driver.health().state, DeviceState::lost);
  EXPECT_EQ(rig.driver.health().stuck_events, 1u);
}

TEST(Srf02Driver, StuckBusCostsAtMostOneTimeoutPerCallThenStops) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock.now_us()), DeviceState::ok);
  rig.ranger.faults().bus_stuck = true;
  RangeSample s;
  rig.clock.advance_us(Srf02::kRangingWaitUs);
  for (int call = 0; call < 20; ++call) {
    const auto t0 = rig.clock.now_us();
    rig.driver.update(t0, s);
    EXPECT_LE(rig.clock.now_us() - t0, Srf02::kTimeoutUs);
  }
  EXPECT_EQ(rig.driver.health().state, DeviceState::lost);
  EXPECT_EQ(rig.driver.health().timeouts, static_cast<uint32_t>(Srf02::kLossLimit));
}

}  // namespace
