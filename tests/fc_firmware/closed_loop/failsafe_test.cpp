// Closed loop: what the FC does when its detector link or a sensor goes away.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "fc/failsafe/failsafe.hpp"
#include "helpers/sim_vehicle.hpp"

namespace {

using fc::mission::LegKind;
using fc_test::SimVehicle;
using protocols::FlightMode;
namespace flags = fc::failsafe::flags;

fc::mission::Mission cruise_mission() {
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 2.0f});
  m.add({LegKind::hold_velocity, 0.5f, 0.0f, 30.0f});
  return m;
}

TEST(ClosedLoopFailsafe, DetectorSilenceHoversWithinTheLinkTimeoutAndResumes) {
  fc::Params p;
  SimVehicle v(p, cruise_mission());
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::cruise; }, 20.0));
  v.run_for_s(3.0);
  ASSERT_NEAR(v.quad.velocity.x, 0.5, 0.05);

  v.detector.enabled = false;  // the detector board goes quiet
  const double t_cut = v.t_s();
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::failsafe; }, 2.0));
  const double reaction = v.t_s() - t_cut;
  EXPECT_LT(reaction, p.link_timeout_ms * 1e-3 + 0.05);  // the stated time, plus a frame and a cycle
  EXPECT_GT(reaction, p.link_timeout_ms * 1e-3 - 0.05);
  EXPECT_TRUE(v.fc->failsafe().flags & flags::detector_link_lost);
  EXPECT_EQ(v.fc->commands().stats().link_timeouts, 1u);

  v.run_for_s(3.0);  // it stops and holds where it is
  EXPECT_LT(std::fabs(v.quad.velocity.x), 0.05);
  EXPECT_NEAR(v.quad.position.z, p.takeoff_height_m, 0.05);
  const double x_hold = v.quad.position.x;
  v.run_for_s(2.0);
  EXPECT_NEAR(v.quad.position.x, x_hold, 0.05);

  v.detector.enabled = true;  // back: the mission goes on
  v.detector.next_us = v.clock.now_us();
  v.run_for_s(3.0);
  EXPECT_EQ(v.fc->mode(), FlightMode::cruise);
  EXPECT_NEAR(v.quad.velocity.x, 0.5, 0.05);
}

TEST(ClosedLoopFailsafe, ImuLostInFlightDisarms) {
  fc::Params p;
  SimVehicle v(p, cruise_mission());
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::cruise; }, 20.0));
  v.imu.faults().no_answer = true;
  ASSERT_TRUE(v.run_until([&] { return !v.fc->armed(); }, 0.1));
  for (uint8_t i = 0; i < 4; ++i) EXPECT_EQ(v.pwm.pulse_us(i), 1000);
  EXPECT_EQ(v.fc->mode(), FlightMode::failsafe);
  EXPECT_TRUE(v.fc->failsafe().flags & flags::imu_lost);
  EXPECT_EQ(v.fc->imu_health().nacks, static_cast<uint32_t>(fc::drivers::Mpu6050::kLossLimit));
  v.imu.faults().no_answer = false;  // a lost IMU is not trusted again in this flight
  v.run_for_s(1.0);
  EXPECT_FALSE(v.fc->armed());
}

TEST(ClosedLoopFailsafe, RangerLostHoldsClimbRateAndReports) {
  fc::Params p;
  SimVehicle v(p, cruise_mission());
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::cruise; }, 20.0));
  v.ranger.faults().no_answer = true;
  ASSERT_TRUE(v.run_until([&] { return (v.fc->failsafe().flags & flags::ranger_lost) != 0; }, 1.0));
  EXPECT_EQ(v.fc->mode(), FlightMode::failsafe);
  const double z0 = v.quad.position.z;
  v.run_for_s(5.0);
  EXPECT_TRUE(v.fc->armed());
  EXPECT_NEAR(v.quad.position.z, z0, 0.25);  // climb rate held on the accelerometer alone
  EXPECT_LT(std::fabs(v.quad.velocity.x), 0.1);  // mission paused: holding position
  EXPECT_GE(v.fc->ranger_health().nacks, static_cast<uint32_t>(fc::drivers::Srf02::kLossLimit));
}

TEST(ClosedLoopFailsafe, FlowLostHoldsLevelAndHeight) {
  fc::Params p;
  SimVehicle v(p, cruise_mission());
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::cruise; }, 20.0));
  v.flow.faults().frozen_data = true;
  ASSERT_TRUE(v.run_until([&] { return (v.fc->failsafe().flags & flags::flow_lost) != 0; }, 1.0));
  EXPECT_EQ(v.fc->mode(), FlightMode::failsafe);
  EXPECT_EQ(v.fc->setpoint().horizontal, fc::control::HorizontalMode::level);
  v.run_for_s(3.0);
  EXPECT_TRUE(v.fc->armed());
  EXPECT_NEAR(v.quad.position.z, p.takeoff_height_m, 0.05);
  EXPECT_LT(std::fabs(v.fc->estimate().attitude.pitch()), 0.03);  // level
  EXPECT_EQ(v.fc->flow_health().stuck_events, 1u);
}

TEST(ClosedLoopFailsafe, MissingDeviceAtBootKeepsItOnTheGround) {
  fc::Params p;
  SimVehicle v(p, cruise_mission(), 3, [](SimVehicle& s) { s.flow.faults().no_answer = true; });
  v.run_for_s(10.0);
  EXPECT_FALSE(v.fc->armed());
  EXPECT_EQ(v.fc->sequencer().phase(), fc::mission::Phase::idle);
  EXPECT_TRUE(v.fc->failsafe().flags & flags::device_missing_at_boot);
  EXPECT_EQ(v.fc->flow_health().state, fc::drivers::DeviceState::absent);
  EXPECT_DOUBLE_EQ(v.quad.position.z, 0.0);
  // and the console said why
  const std::string console(v.console_uart.written().begin(), v.console_uart.written().end());
  EXPECT_NE(console.find("flow=absent"), std::string::npos) << console;
}

TEST(ClosedLoopFailsafe, ParameterOutOfRangeIsNamedAndNotArmable) {
  fc::Params p;
  p.rate_kp = 500.0f;
  SimVehicle v(p, cruise_mission());
  v.run_for_s(5.0);
  EXPECT_FALSE(v.fc->armed());
  EXPECT_TRUE(v.fc->failsafe().flags & flags::params_invalid);
  const std::string console(v.console_uart.written().begin(), v.console_uart.written().end());
  EXPECT_NE(console.find("parameter rate_kp out of range [0, 100]"), std::string::npos) << console;
}

}  // namespace
