#include "emulators/esc_motor/esc_motor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using emulators::esc_motor::EscMotor;
using emulators::esc_motor::Spin;

void run(EscMotor& m, double pulse_us, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 1000.0 + 0.5); ++i) {
    m.set_pulse_us(pulse_us);
    m.step(0.001);
  }
}

TEST(EscMotor, FullThrottleReachesMaximumThrustWithTheStatedLag) {
  EscMotor m(Spin::clockwise);
  const auto& p = m.params();
  run(m, 2000, p.tau_up_s);  // one time constant: 63 %
  EXPECT_NEAR(m.rotor_speed_radps(), p.max_speed_radps * (1.0 - std::exp(-1.0)), 2.0);
  run(m, 2000, 10 * p.tau_up_s);
  EXPECT_NEAR(m.rotor_speed_radps(), p.max_speed_radps, 0.5);
  EXPECT_NEAR(m.thrust_n(), 6.0, 0.01);  // the table's k_thrust * w_max^2
}

TEST(EscMotor, ThrustIsQuadraticInThrottle) {
  EscMotor m(Spin::clockwise);
  run(m, 1500, 1.0);
  EXPECT_NEAR(m.throttle(), 0.5, 1e-9);
  EXPECT_NEAR(m.thrust_n(), 6.0 * 0.25, 0.01);
}

TEST(EscMotor, ReactionTorqueOpposesTheRotor) {
  EscMotor cw(Spin::clockwise), ccw(Spin::counter_clockwise);
  run(cw, 1600, 1.0);
  run(ccw, 1600, 1.0);
  EXPECT_GT(cw.reaction_torque_nm(), 0.0);   // a clockwise rotor turns the body counter-clockwise (+z)
  EXPECT_LT(ccw.reaction_torque_nm(), 0.0);
  EXPECT_NEAR(cw.reaction_torque_nm() / cw.thrust_n(), cw.params().k_torque / cw.params().k_thrust, 1e-12);
}

TEST(EscMotor, BelowStartThrottleAndInvalidPulsesStopTheMotor) {
  EscMotor m(Spin::clockwise);
  run(m, 1040, 1.0);
  EXPECT_DOUBLE_EQ(m.rotor_speed_radps(), 0.0);
  run(m, 1800, 1.0);
  run(m, 3000, 1.0);  // not a valid ESC pulse: treated as no signal
  EXPECT_LT(m.rotor_speed_radps(), 1.0);
}

TEST(EscMotor, SignalLossStopsTheMotorAfterTheTimeout) {
  EscMotor m(Spin::clockwise);
  run(m, 1700, 1.0);
  const double w = m.rotor_speed_radps();
  for (int i = 0; i < 50; ++i) m.step(0.001);  // no pulses for 50 ms: still running
  EXPECT_NEAR(m.rotor_speed_radps(), w, 1.0);
  for (int i = 0; i < 600; ++i) m.step(0.001);
  EXPECT_LT(m.rotor_speed_radps(), 0.05 * w);
}

TEST(EscMotor, SlowsDownWithItsOwnTimeConstant) {
  EscMotor m(Spin::clockwise);
  run(m, 2000, 1.0);
  run(m, 1000, m.params().tau_down_s);
  EXPECT_NEAR(m.rotor_speed_radps(), m.params().max_speed_radps * std::exp(-1.0), 2.0);
}

}  // namespace
