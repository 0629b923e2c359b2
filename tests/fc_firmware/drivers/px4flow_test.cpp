// PX4Flow driver against the emulator's integral frame, in-process.
#include "fc/drivers/px4flow.hpp"

#include <gtest/gtest.h>

#include "emulators/bus/i2c_bus.hpp"
#include "emulators/px4flow/px4flow_emulator.hpp"
#include "test_support/i2c_over_bus.hpp"

namespace {

using emulators::px4flow::FlowState;
using emulators::px4flow::Px4FlowEmulator;
using fc::drivers::DeviceState;
using fc::drivers::FlowSample;
using fc::drivers::Px4Flow;

struct Rig {
  test_support::SimClock clock;
  emulators::bus::I2cBus bus;
  Px4FlowEmulator flow{7};
  test_support::I2cOverBus i2c{bus, clock};
  Px4Flow driver{i2c, 0x42};
  FlowState state;
  Rig() {
    bus.attach(flow);
    flow.params().flow_noise_sd_radps = 0.0;
    flow.params().gyro_noise_sd_radps = 0.0;
    state.height_m = 1.0;
    // physics at 1 kHz feeds the physical face
    clock.set_stepper([this](uint64_t from, uint64_t to) {
      for (uint64_t t = from + 1000; t <= to; t += 1000) flow.set_state(t, state);
    });
  }
  bool read_after_ms(int ms, FlowSample& s) { clock.advance_us(1000u * ms); return driver.read(s); }
};

TEST(Px4FlowDriver, IntegralFrameScalesToRadiansAndSeconds) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(), DeviceState::ok);
  rig.state.body_velocity_mps = {0.6, -0.2, 0.0};
  rig.state.body_rate_radps = {0.0, 0.0, 0.3};
  rig.state.height_m = 1.5;
  FlowSample s;
  ASSERT_TRUE(rig.read_after_ms(10, s));  // the state took effect from the first ms
  ASSERT_TRUE(rig.read_after_ms(10, s));
  EXPECT_NEAR(s.dt_s, 0.010f, 1e-6f);
  EXPECT_EQ(s.frames, 4);  // 400 Hz camera
  // flow_y = w_y - v_x / d, flow_x = w_x + v_y / d (one LSB = 1e-4 rad)
  EXPECT_NEAR(s.flow_y_rad, -0.6f / 1.5f * 0.010f, 1.5e-4f);
  EXPECT_NEAR(s.flow_x_rad, -0.2f / 1.5f * 0.010f, 1.5e-4f);
  EXPECT_NEAR(s.gyro_z_rad, 0.3f * 0.010f, 1.5e-4f);
  EXPECT_NEAR(s.ground_distance_m, 1.5f, 1e-3f);
  EXPECT_NEAR(s.temperature_c, 30.0f, 0.01f);
  EXPECT_EQ(s.quality, 255);
}

TEST(Px4FlowDriver, ReadoutRestartsIntegration) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(), DeviceState::ok);
  rig.state.body_rate_radps = {0.5, 0.0, 0.0};
  FlowSample a, b;
  ASSERT_TRUE(rig.read_after_ms(20, a));
  ASSERT_TRUE(rig.read_after_ms(5, b));
  EXPECT_NEAR(b.dt_s, 0.005f, 1e-6f);
  EXPECT_NEAR(b.gyro_x_rad, 0.5f * 0.005f, 1.5e-4f);
  EXPECT_NEAR(b.flow_x_rad, b.gyro_x_rad, 1.5e-4f);  // rotation in place: flow = gyro
}

TEST(Px4FlowDriver, QualityFollowsTexture) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(), DeviceState::ok);
  rig.state.texture_quality = 0.2;
  FlowSample s;
  ASSERT_TRUE(rig.read_after_ms(10, s));
  rig.state.body_rate_radps.x = 0.1;  // a new frame, not a repeat of the last one
  ASSERT_TRUE(rig.read_after_ms(10, s));
  EXPECT_EQ(s.quality, 51);
}

TEST(Px4FlowDriver, AnotherDeviceAtTheAddressIsWrongIdentity) {
  Rig rig;
  rig.flow.faults().wrong_identity = true;
  EXPECT_EQ(rig.driver.init(), DeviceState::wrong_identity);
}

TEST(Px4FlowDriver, NackIsAbsentAtInitAndCountedInFlight) {
  Rig rig;
  rig.flow.faults().no_answer = true;
  EXPECT_EQ(rig.driver.init(), DeviceState::absent);
  Rig live;
  ASSERT_EQ(live.driver.init(), DeviceState::ok);
  live.flow.faults().no_answer = true;
  FlowSample s;
  for (int i = 0; i < Px4Flow::kLossLimit; ++i) EXPECT_FALSE(live.read_after_ms(10, s));
  EXPECT_EQ(live.driver.health().state, DeviceState::lost);
  EXPECT_EQ(live.driver.health().nacks, static_cast<uint32_t>(Px4Flow::kLossLimit));
}

TEST(Px4FlowDriver, FrozenFramesAreStuck) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(), DeviceState::ok);
  FlowSample s;
  ASSERT_TRUE(rig.read_after_ms(10, s));
  rig.flow.faults().frozen_data = true;
  int fresh = 0;
  for (int i = 0; i < Px4Flow::kStuckReads + 1; ++i) fresh += rig.read_after_ms(10, s) ? 1 : 0;
  EXPECT_LE(fresh, 1);  // the first frozen frame still differs from the last good one
  EXPECT_EQ(rig.driver.health().state, DeviceState::lost);
  EXPECT_EQ(rig.driver.health().stuck_events, 1u);
}

TEST(Px4FlowDriver, StuckBusTimesOut) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(), DeviceState::ok);
  rig.flow.faults().bus_stuck = true;
  FlowSample s;
  const auto t0 = rig.clock.now_us();
  EXPECT_FALSE(rig.driver.read(s));
  EXPECT_EQ(rig.clock.now_us() - t0, Px4Flow::kTimeoutUs);
  EXPECT_EQ(rig.driver.health().timeouts, 1u);
}

}  // namespace
