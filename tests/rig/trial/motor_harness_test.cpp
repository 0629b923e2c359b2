// The FC-timer -> ESC -> rotor wiring of a trial (rig/trial/motor_harness).
#include "rig/trial/motor_harness.hpp"

#include <gtest/gtest.h>

#include "rig/world/vehicle_params_file.hpp"

namespace rig::trial {
namespace {

world::VehicleParams quad330() {
  return world::load_vehicle_params(std::string(RIG_FIXTURES_DIR) + "/vehicles/quad330.yaml");
}

double thrust_sum_n(const std::array<world::RotorLoad, MotorHarness::kChannels>& loads) {
  double sum = 0.0;
  for (const auto& l : loads) sum += l.thrust_n;
  return sum;
}

// A timer repeats its latched pulse every frame: a hover command written once
// must keep the motors turning long after the ESC's 0.1 s signal timeout.
TEST(MotorHarness, ALatchedPulseKeepsTheMotorsRunning) {
  const world::VehicleParams v = quad330();
  MotorHarness h(v);
  for (int ch = 0; ch < MotorHarness::kChannels; ++ch) h.set_pulse_us(ch, 1600.0);
  std::array<world::RotorLoad, MotorHarness::kChannels> loads{};
  for (int i = 0; i < 3000; ++i) loads = h.step(0.001);  // 3 s with no new write
  // Steady state of the ESC model: throttle 0.6 of the 1000-2000 us range.
  const double w_radps = 0.6 * v.max_rotor_speed_rad_s;
  const double expected_n = 4 * v.thrust_coefficient_n_per_rad2_s2 * w_radps * w_radps;
  EXPECT_NEAR(thrust_sum_n(loads), expected_n, 1e-6 * expected_n);
}

// Writing 0 turns the timer output off: the ESC sees no valid pulse and stops.
TEST(MotorHarness, AnOutputSwitchedOffStopsItsMotor) {
  MotorHarness h(quad330());
  h.set_pulse_us(0, 1600.0);
  for (int i = 0; i < 500; ++i) h.step(0.001);
  h.set_pulse_us(0, 0.0);
  std::array<world::RotorLoad, MotorHarness::kChannels> loads{};
  for (int i = 0; i < 1000; ++i) loads = h.step(0.001);
  EXPECT_LT(thrust_sum_n(loads), 1e-3);
}

// A channel the firmware never wrote stays stopped (no pulse ever seen).
TEST(MotorHarness, AnUnwrittenChannelStaysStopped) {
  MotorHarness h(quad330());
  std::array<world::RotorLoad, MotorHarness::kChannels> loads{};
  for (int i = 0; i < 200; ++i) loads = h.step(0.001);
  EXPECT_EQ(thrust_sum_n(loads), 0.0);
}

}  // namespace
}  // namespace rig::trial
