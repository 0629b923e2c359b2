#include "fc/control/mixer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using fc::control::Mixer;
using fc::math::Vec3;

// The torques four motor thrusts produce on the X frame of board_pinout.hpp.
Vec3 torque_of(const float* f, const fc::Params& p) {
  const float a = p.arm_length_m / std::sqrt(2.0f), k = p.yaw_torque_per_thrust_m;
  return {a * (f[0] - f[1] - f[2] + f[3]), -a * (f[0] + f[1] - f[2] - f[3]), k * (f[0] - f[1] + f[2] - f[3])};
}

TEST(Mixer, ProducesTheAskedThrustAndTorques) {
  fc::Params p;
  Mixer m(p);
  const Vec3 tau{0.05f, -0.08f, 0.01f};
  const auto out = m.mix(10.0f, tau);
  EXPECT_FALSE(out.saturated);
  const Vec3 got = torque_of(out.thrust_n, p);
  EXPECT_NEAR(got.x, tau.x, 1e-5f);
  EXPECT_NEAR(got.y, tau.y, 1e-5f);
  EXPECT_NEAR(got.z, tau.z, 1e-5f);
  EXPECT_NEAR(out.thrust_n[0] + out.thrust_n[1] + out.thrust_n[2] + out.thrust_n[3], 10.0f, 1e-4f);
}

TEST(Mixer, PositiveRollTorqueSpeedsUpTheLeftMotors) {
  fc::Params p;
  const auto out = Mixer(p).mix(10.0f, {0.1f, 0.0f, 0.0f});
  EXPECT_GT(out.thrust_n[0], out.thrust_n[1]);  // front-left > front-right
  EXPECT_GT(out.thrust_n[3], out.thrust_n[2]);  // rear-left > rear-right
}

TEST(Mixer, AtSaturationYawGivesWayAndRollPitchSurvive) {
  fc::Params p;
  const Vec3 tau{0.2f, 0.0f, 0.2f};
  const auto out = Mixer(p).mix(22.0f, tau);
  EXPECT_TRUE(out.saturated);
  for (float f : out.thrust_n) EXPECT_LE(f, p.motor_thrust_max_n + 1e-5f);
  const Vec3 got = torque_of(out.thrust_n, p);
  EXPECT_NEAR(got.x, tau.x, 1e-4f);
  EXPECT_NEAR(got.z, 0.0f, 1e-4f);
}

TEST(Mixer, PulseFollowsTheThrustCurve) {
  fc::Params p;
  Mixer m(p);
  EXPECT_EQ(m.pulse_for_thrust(0.0f), 1000);
  EXPECT_EQ(m.pulse_for_thrust(p.motor_thrust_max_n), 2000);
  EXPECT_EQ(m.pulse_for_thrust(p.motor_thrust_max_n * 0.25f), 1500);  // F = Fmax t^2
  for (uint16_t pulse : Mixer::stopped().pulse_us) EXPECT_EQ(pulse, 1000);
}

}  // namespace
