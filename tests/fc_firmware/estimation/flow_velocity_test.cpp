// Horizontal velocity from the PX4Flow (emulator + driver): right while the
// vehicle rotates in place, and while it translates and tilts.
#include "fc/estimation/flow_velocity.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "emulators/bus/i2c_bus.hpp"
#include "emulators/px4flow/px4flow_emulator.hpp"
#include "fc/drivers/px4flow.hpp"
#include "test_support/i2c_over_bus.hpp"

namespace {

using fc::math::Quat;
using fc::math::Vec3;

struct FlowRig {
  test_support::SimClock clock;
  emulators::bus::I2cBus bus;
  emulators::px4flow::Px4FlowEmulator flow{9};
  test_support::I2cOverBus i2c{bus, clock};
  fc::drivers::Px4Flow driver{i2c, 0x42};
  // truth, advanced by the stepper at 1 kHz
  Quat attitude{};
  Vec3 world_velocity{};
  float height_m = 1.0f;
  Vec3 (*rate_of_time)(double t) = nullptr;
  Vec3 body_rate{};

  FlowRig() {
    bus.attach(flow);
    clock.set_stepper([this](uint64_t from, uint64_t to) {
      for (uint64_t t = from + 1000; t <= to; t += 1000) {
        body_rate = rate_of_time ? rate_of_time(static_cast<double>(t) * 1e-6) : Vec3{};
        attitude.integrate(body_rate, 0.001f);
        height_m += world_velocity.z * 0.001f;
        const Vec3 vb = attitude.rotate_inverse(world_velocity);
        emulators::px4flow::FlowState st;
        st.body_velocity_mps = {vb.x, vb.y, vb.z};
        st.body_rate_radps = {body_rate.x, body_rate.y, body_rate.z};
        st.height_m = height_m;
        st.tilt_cos = attitude.rotate({0.0f, 0.0f, 1.0f}).z;
        flow.set_state(t, st);
      }
    });
    EXPECT_EQ(driver.init(), fc::drivers::DeviceState::ok);
  }
};

// Wobbling in roll and pitch and turning in yaw, over a fixed spot.
Vec3 wobble(double t) {
  return {static_cast<float>(1.2 * std::sin(2 * 3.14159 * 1.5 * t)),
          static_cast<float>(0.9 * std::cos(2 * 3.14159 * 1.1 * t)), 0.8f};
}

TEST(FlowVelocity, NearZeroWhileRotatingInPlace) {
  FlowRig rig;
  rig.rate_of_time = wobble;
  double sum_sq = 0.0, raw_sum_sq = 0.0;
  int n = 0;
  for (int i = 0; i < 300; ++i) {  // 3 s at 100 Hz
    rig.clock.advance_us(10000);
    fc::drivers::FlowSample s;
    ASSERT_TRUE(rig.driver.read(s));
    const auto v = fc::estimation::flow_velocity(s, rig.attitude, rig.height_m, 0.0f, {});
    ASSERT_TRUE(v.valid);
    sum_sq += v.world_mps.x * v.world_mps.x + v.world_mps.y * v.world_mps.y;
    // what the same flow would give without removing the rotation
    const float d = rig.height_m;
    raw_sum_sq += std::pow(d * s.flow_y_rad / s.dt_s, 2) + std::pow(d * s.flow_x_rad / s.dt_s, 2);
    ++n;
  }
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_LT(rms, 0.06);                      // flow noise only
  EXPECT_GT(std::sqrt(raw_sum_sq / n), 0.5);  // the rotation was large: uncompensated it would read ~1 m/s
}

TEST(FlowVelocity, RightSpeedAndDirectionWhileTranslatingAndTilted) {
  FlowRig rig;
  rig.attitude = Quat::from_euler(0.15f, 0.2f, 0.7f);
  rig.world_velocity = {0.8f, -0.4f, 0.1f};
  rig.height_m = 1.5f;
  rig.flow.params().flow_noise_sd_radps = 0.0;
  rig.flow.params().gyro_noise_sd_radps = 0.0;
  rig.clock.advance_us(10000);
  fc::drivers::FlowSample s;
  rig.driver.read(s);
  for (int i = 0; i < 20; ++i) {
    rig.clock.advance_us(10000);
    ASSERT_TRUE(rig.driver.read(s));
    const auto v = fc::estimation::flow_velocity(s, rig.attitude, rig.height_m, 0.1f, {});
    ASSERT_TRUE(v.valid);
    EXPECT_NEAR(v.world_mps.x, 0.8f, 0.02f);
    EXPECT_NEAR(v.world_mps.y, -0.4f, 0.02f);
  }
}

TEST(FlowVelocity, PoorTextureOrNoHeightIsNotAMeasurement) {
  fc::drivers::FlowSample s;
  s.dt_s = 0.01f;
  s.quality = 30;
  EXPECT_FALSE(fc::estimation::flow_velocity(s, Quat{}, 1.0f, 0.0f, {}).valid);
  s.quality = 200;
  EXPECT_FALSE(fc::estimation::flow_velocity(s, Quat{}, 0.05f, 0.0f, {}).valid);
  EXPECT_TRUE(fc::estimation::flow_velocity(s, Quat{}, 1.0f, 0.0f, {}).valid);
}

}  // namespace
