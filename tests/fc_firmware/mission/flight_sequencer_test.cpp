// FlightSequencer on its own, fed a hand-made estimate: how a leg goes on
// after an escape. A hover brakes to a stop and holds where the vehicle
// stopped (not where the escape ended: holding that overshot and flew back,
// docs/fc_firmware.md "Escapes"); a forward leg goes straight on.
#include <gtest/gtest.h>

#include <cmath>

#include "fc/mission/flight_sequencer.hpp"

namespace {

using fc::control::HorizontalMode;
using fc::mission::FlightSequencer;
using fc::mission::LegKind;
using fc::mission::Mission;
using fc::mission::Phase;
using protocols::EscapeCommand;
using protocols::FlightMode;

constexpr float kDt = 1.0f / static_cast<float>(fc::kLoopRateHz);

struct Bench {
  fc::Params p;
  FlightSequencer seq;
  fc::estimation::StateEstimate est;
  fc::command::EscapeDemand demand;
  fc::failsafe::Decision fs;
  hal::TimeUs now_us = 0;
  fc::mission::SequencerOutput out;

  explicit Bench(const Mission& m) : seq(p, m) {
    fs.armable = true;
    est.height_m = 0.0f;
  }
  // One control cycle; the estimate moves with its own velocity.
  void step() {
    now_us += fc::kLoopPeriodUs;
    est.position_m.x += est.velocity_mps.x * kDt;
    est.position_m.y += est.velocity_mps.y * kDt;
    out = seq.step(now_us, kDt, est, demand, fs, p.mass_kg * 9.81f);
  }
  // Arms, takes off (the estimate jumps to the mission's height) and enters the legs.
  void fly_to_legs() {
    ASSERT_TRUE(seq.request_arm());
    for (int i = 0; i < 20000 && seq.phase() != Phase::legs; ++i) {
      if (seq.phase() == Phase::takeoff) est.height_m = seq.altitude_m();
      est.position_m.z = est.height_m;
      step();
    }
    ASSERT_EQ(seq.phase(), Phase::legs);
  }
  void run_s(float s) {
    for (int i = 0; i < static_cast<int>(std::lround(s / kDt)); ++i) step();
  }
  // A left side-step at 1 m/s for 0.5 s after the refractory time; returns
  // the estimate's position when the escape ended.
  fc::math::Vec3 side_step_left() {
    run_s(p.escape_refractory_ms * 1e-3f + 0.1f);
    demand.active = true;
    demand.command = EscapeCommand::left;
    demand.body_velocity_mps = {0.0f, p.speed0_mps, 0.0f};
    demand.seq = 42;
    step();
    EXPECT_EQ(out.mode, FlightMode::escape);
    est.velocity_mps = {0.0f, 1.0f, 0.0f};
    run_s(0.5f);
    demand = {};
    const fc::math::Vec3 end = est.position_m;
    step();
    return end;
  }
};

Mission hover_mission() {
  Mission m;
  m.land_at_end = false;
  m.add({LegKind::hover, 0.0f, 0.0f, 60.0f});
  return m;
}

TEST(FlightSequencerBrake, AHoverBrakesAfterAnEscapeAndHoldsWhereTheVehicleStops) {
  Bench b(hover_mission());
  b.fly_to_legs();
  const fc::math::Vec3 escape_end = b.side_step_left();
  // Braking: zero velocity on the escape's loops, at most escape_brake_accel_mps2.
  EXPECT_EQ(b.out.mode, FlightMode::hover);
  EXPECT_EQ(b.out.setpoint.horizontal, HorizontalMode::velocity);
  EXPECT_EQ(b.out.setpoint.velocity_mps.y, 0.0f);
  EXPECT_EQ(b.out.setpoint.accel_max_mps2, b.p.escape_brake_accel_mps2);
  EXPECT_EQ(b.out.setpoint.vel_kp_per_s, b.p.escape_vel_kp);
  EXPECT_EQ(b.out.setpoint.att_kp_per_s, b.p.escape_att_kp);

  // The vehicle decelerates at 2 m/s^2; the brake lasts until it has been
  // below escape_brake_done_mps for a quarter of a second.
  float stopped_y = 0.0f;
  bool below = false;
  float below_s = 0.0f;
  int cycles = 0;
  while (b.out.setpoint.horizontal == HorizontalMode::velocity && cycles < 5000) {
    const float v = b.est.velocity_mps.y - 2.0f * kDt;
    b.est.velocity_mps.y = v > 0.0f ? v : 0.0f;
    if (!below && b.est.velocity_mps.y < b.p.escape_brake_done_mps) below = true;
    if (below) below_s += kDt;
    stopped_y = b.est.position_m.y;
    b.step();
    ++cycles;
  }
  ASSERT_EQ(b.out.setpoint.horizontal, HorizontalMode::position) << "the brake never ended";
  EXPECT_NEAR(below_s, 0.25f, 2.5f * kDt);
  // The spot is where it stopped, 1 m/s at 2 m/s^2 = 0.25 m past the escape's end.
  EXPECT_NEAR(b.out.setpoint.position_m.y, stopped_y, 0.01f);
  EXPECT_NEAR(b.out.setpoint.position_m.y - escape_end.y, 0.25f, 0.03f);
  EXPECT_NEAR(b.out.setpoint.position_m.x, escape_end.x, 1e-4f);
  EXPECT_NEAR(b.out.setpoint.position_m.z, b.seq.altitude_m(), 0.01f);
  // And it keeps holding it.
  b.run_s(2.0f);
  EXPECT_EQ(b.out.setpoint.horizontal, HorizontalMode::position);
  EXPECT_NEAR(b.out.setpoint.position_m.y, stopped_y, 0.01f);
}

TEST(FlightSequencerBrake, ABrakeThatNeverSettlesTakesTheSpotAfterTwoSeconds) {
  Bench b(hover_mission());
  b.fly_to_legs();
  b.side_step_left();
  b.est.velocity_mps = {0.0f, 0.3f, 0.0f};  // an estimate that never slows (a gust, a bias)
  int cycles = 1;
  while (b.out.setpoint.horizontal == HorizontalMode::velocity && cycles < 5000) {
    b.step();
    ++cycles;
  }
  EXPECT_NEAR(cycles * kDt, 2.0f, 2.5f * kDt);
  EXPECT_NEAR(b.out.setpoint.position_m.y, b.est.position_m.y, 0.01f);
}

TEST(FlightSequencerBrake, AForwardLegGoesStraightOnWithoutBraking) {
  Mission m;
  m.land_at_end = false;
  m.add({LegKind::hold_velocity, 0.5f, 0.0f, 60.0f});
  Bench b(m);
  b.fly_to_legs();
  b.side_step_left();
  EXPECT_EQ(b.out.mode, FlightMode::cruise);
  EXPECT_EQ(b.out.setpoint.horizontal, HorizontalMode::velocity);
  EXPECT_NEAR(b.out.setpoint.velocity_mps.x, 0.5f, 1e-6f);
  EXPECT_EQ(b.out.setpoint.accel_max_mps2, 0.0f) << "the cruise's own limit, not the brake's";
}

TEST(FlightSequencerBrake, AnEscapeDuringTheBrakeIsFlown) {
  Bench b(hover_mission());
  b.p.escape_refractory_ms = 0.0f;
  b.seq = FlightSequencer(b.p, hover_mission());
  b.fly_to_legs();
  b.side_step_left();
  ASSERT_EQ(b.out.setpoint.horizontal, HorizontalMode::velocity);
  b.demand.active = true;
  b.demand.command = EscapeCommand::up;
  b.demand.body_velocity_mps = {0.0f, 0.0f, b.p.speed0_mps};
  b.demand.seq = 43;
  b.step();
  EXPECT_EQ(b.out.mode, FlightMode::escape);
  EXPECT_NE(b.out.setpoint.accel_max_mps2, b.p.escape_brake_accel_mps2);
}

}  // namespace
