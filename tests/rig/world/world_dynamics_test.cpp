// The vehicle's rigid-body response to rotor loads, gravity and drag.
#include <gtest/gtest.h>

#include <cmath>

#include "test_worlds.hpp"

namespace rig::world {
namespace {
using namespace testing;

TEST(WorldDynamics, HoverThrustHoldsTheVehicleStill) {
  World w(hover_spec());
  hold_hover(w);
  run_for(w, 2.0);
  const TrueState s = w.true_state();
  EXPECT_NEAR(s.time_s, 2.0, 1e-12);
  EXPECT_NEAR(s.position_m.x(), 0.0, 1e-9);
  EXPECT_NEAR(s.position_m.y(), 0.0, 1e-9);
  EXPECT_NEAR(s.position_m.z(), 1.0, 1e-6);
  EXPECT_NEAR(s.velocity_mps.norm(), 0.0, 1e-6);
  EXPECT_NEAR(s.angular_rate_body_rad_s.norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.height_above_floor_m, 1.0, 1e-6);
  // An accelerometer in hover reads +g along body z.
  EXPECT_NEAR(s.specific_force_body_mps2.x(), 0.0, 1e-6);
  EXPECT_NEAR(s.specific_force_body_mps2.y(), 0.0, 1e-6);
  EXPECT_NEAR(s.specific_force_body_mps2.z(), 9.80665, 1e-6);
  EXPECT_TRUE(w.collisions().empty());
}

TEST(WorldDynamics, NoThrustFallsAtGAndDragSlowsTheFall) {
  WorldSpec vacuum = hover_spec();
  vacuum.vehicle.linear_drag_n_s_per_m.setZero();
  vacuum.vehicle.quadratic_drag_n_s2_per_m2.setZero();
  World w(vacuum);
  run_for(w, 0.2);
  const TrueState s = w.true_state();
  EXPECT_NEAR(s.velocity_mps.z(), -9.80665 * 0.2, 1e-9);
  EXPECT_NEAR(s.position_m.z(), 1.0 - 0.5 * 9.80665 * 0.04, 9.80665 * 0.2 * 0.001);
  // Free fall: the accelerometer reads nothing.
  EXPECT_NEAR(s.specific_force_body_mps2.norm(), 0.0, 1e-9);

  World air(hover_spec());
  run_for(air, 0.2);
  const TrueState a = air.true_state();
  // Drag up = (0.35 v + 0.03 v^2) on 1 kg, which the accelerometer feels; drag
  // uses the velocity at the start of the step (one step of g = 0.0098 m/s less).
  const double v = -a.velocity_mps.z();
  EXPECT_NEAR(a.specific_force_body_mps2.z(), 0.35 * v + 0.03 * v * v, 6e-3);
  EXPECT_GT(a.velocity_mps.z(), s.velocity_mps.z() + 0.05);
}

TEST(WorldDynamics, ThrustStepGivesExpectedAcceleration) {
  WorldSpec spec = hover_spec();
  spec.vehicle.linear_drag_n_s_per_m.setZero();
  spec.vehicle.quadratic_drag_n_s2_per_m2.setZero();
  World w(spec);
  const double extra_n = 0.5;  // per rotor: 2 N in all on 1 kg
  const double t = hover_thrust(spec) + extra_n;
  w.set_rotor_thrusts({t, t, t, t});
  w.step();
  EXPECT_NEAR(w.true_state().specific_force_body_mps2.z(), 9.80665 + 2.0, 1e-9);
  run_for(w, 0.499);
  const TrueState s = w.true_state();
  EXPECT_NEAR(s.velocity_mps.z(), 2.0 * 0.5, 1e-9);
  // Semi-implicit Euler: z_n = a dt^2 n (n + 1) / 2 against the exact a t^2 / 2.
  EXPECT_NEAR(s.position_m.z() - 1.0, 0.5 * 2.0 * 0.25, 2.0 * 0.5 * 0.001);
  EXPECT_NEAR(s.position_m.x(), 0.0, 1e-9);
}

TEST(WorldDynamics, CwRotorsFasterYawsCounterClockwise) {
  WorldSpec spec = hover_spec();
  spec.vehicle.rotational_drag_nm_s_per_rad.setZero();
  World w(spec);
  const double h = hover_thrust(spec);
  const double d = 0.3;
  // Rotors 3 and 4 spin cw: their drag torque on the body is +z (ENU: yaw left).
  w.set_rotor_thrusts({h - d, h - d, h + d, h + d});
  run_for(w, 0.5);
  const TrueState s = w.true_state();
  const double torque = 4.0 * d * spec.vehicle.torque_per_thrust_m();
  const double expected_rate = torque / spec.vehicle.inertia_kg_m2.z() * 0.5;
  EXPECT_GT(s.angular_rate_body_rad_s.z(), 0.0);
  EXPECT_NEAR(s.angular_rate_body_rad_s.z(), expected_rate, expected_rate * 1e-3);
  EXPECT_NEAR(s.angular_rate_body_rad_s.x(), 0.0, 1e-9);
  // The nose (body x) turned from +x towards +y.
  const Eigen::Vector3d nose = s.attitude * Eigen::Vector3d::UnitX();
  EXPECT_GT(nose.y(), 0.0);
  EXPECT_NEAR(std::atan2(nose.y(), nose.x()), 0.5 * expected_rate * 0.5, 0.01);
  EXPECT_NEAR(s.position_m.z(), 1.0, 1e-6);
}

TEST(WorldDynamics, LeftRotorsFasterRollsRightSideDown) {
  WorldSpec spec = hover_spec();
  World w(spec);
  const double h = hover_thrust(spec);
  // Rotors 2 (rear-left) and 3 (front-left) have y > 0; one ccw and one cw, so no yaw.
  w.set_rotor_thrusts({h - 0.1, h + 0.1, h + 0.1, h - 0.1});
  run_for(w, 0.1);
  const TrueState s = w.true_state();
  EXPECT_GT(s.angular_rate_body_rad_s.x(), 0.5);
  EXPECT_NEAR(s.angular_rate_body_rad_s.y(), 0.0, 1e-6);
  EXPECT_NEAR(s.angular_rate_body_rad_s.z(), 0.0, 1e-6);
  // Positive roll about +x lifts the left (+y) side: body y tilts up.
  EXPECT_GT((s.attitude * Eigen::Vector3d::UnitY()).z(), 0.0);
}

TEST(WorldDynamics, RotorSpeedCommandsFollowTheMotorLag) {
  WorldSpec spec = hover_spec();
  World w(spec);
  const double cmd = 600.0;
  w.set_rotor_speed_commands({cmd, cmd, cmd, cmd});
  run_for(w, spec.vehicle.motor_time_constant_s);
  const TrueState s = w.true_state();
  // One time constant: 1 - 1/e of the step.
  EXPECT_NEAR(s.rotor_speed_rad_s[0], cmd * (1.0 - std::exp(-1.0)), 0.5);
  EXPECT_NEAR(s.rotor_thrust_n[0], spec.vehicle.thrust_coefficient_n_per_rad2_s2 * s.rotor_speed_rad_s[0] *
                                       s.rotor_speed_rad_s[0], 1e-9);
  w.set_rotor_speed_commands({5000, -3, cmd, cmd});
  w.step();
  EXPECT_LE(w.true_state().rotor_speed_rad_s[0], spec.vehicle.max_rotor_speed_rad_s);
  EXPECT_GE(w.true_state().rotor_speed_rad_s[1], 0.0);
}

TEST(WorldDynamics, DragOpposesHorizontalMotion) {
  WorldSpec spec = hover_spec();
  spec.start.velocity_mps = {2.0, 0.0, 0.0};
  World w(spec);
  hold_hover(w);
  w.step();
  // -(0.25 * 2 + 0.012 * 4) N on 1 kg.
  EXPECT_NEAR(w.true_state().specific_force_body_mps2.x(), -(0.25 * 2.0 + 0.012 * 4.0), 1e-3);
}

TEST(WorldDynamics, RayDownMeasuresHeightAboveFloor) {
  World w(hover_spec());
  EXPECT_NEAR(w.cast_ray_m({0, 0, 0}, {0, 0, -1}, 5.0), 1.0, 1e-9);
  // Nothing within 0.5 m: the ray reports its range.
  EXPECT_NEAR(w.cast_ray_m({0, 0, 0}, {0, 0, -1}, 0.5), 0.5, 1e-12);
  // Forward to the east wall at x = 5.
  EXPECT_NEAR(w.cast_ray_m({0, 0, 0}, {1, 0, 0}, 20.0), 5.0, 1e-9);
}

}  // namespace
}  // namespace rig::world
