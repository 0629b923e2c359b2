// Closed loop: the detector confirms a collision; the FC escapes along the
// axis and sign of seed Algorithm 1, holds it for the minimum time, and
// goes on with its mission from where the escape left it (a hover leg holds
// the new spot; Algorithm 1's expected speed is 0 once the scene is clear).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>

#include "helpers/sim_vehicle.hpp"

namespace {

using fc::mission::LegKind;
using fc_test::SimVehicle;
using protocols::EscapeCommand;
using protocols::FlightMode;

struct Case {
  EscapeCommand command;
  int axis;     // 1 = y, 2 = z
  double sign;  // expected direction of motion
};

void PrintTo(const Case& c, std::ostream* os) { *os << "escape " << static_cast<int>(c.command); }

class ClosedLoopEscape : public ::testing::TestWithParam<Case> {};

double coord(const SimVehicle& v, int axis) {
  return axis == 0 ? v.quad.position.x : (axis == 1 ? v.quad.position.y : v.quad.position.z);
}

TEST_P(ClosedLoopEscape, MovesAlongTheCommandedAxisThenHoldsWhereItEscapedTo) {
  const Case c = GetParam();
  fc::Params p;
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 40.0f});
  SimVehicle v(p, m);
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::hover; }, 20.0));
  v.run_for_s(2.0);
  const double start[3] = {v.quad.position.x, v.quad.position.y, v.quad.position.z};

  // 0.5 s of confirmed collision (15 results), then the scene is clear again.
  v.detector.collision = true;
  v.detector.escape = c.command;
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::escape; }, 0.2))
      << "no escape within 0.2 s of the first confirming result";
  v.run_for_s(0.5);
  v.detector.collision = false;
  v.detector.escape = EscapeCommand::none;

  // Still escaping for the hold time after the last confirming result.
  double moved = 0.0, worst_other = 0.0;
  double t_release = -1.0;
  const double t0 = v.t_s();
  while (v.t_s() < t0 + 3.0) {
    v.run_for_s(0.01);
    if (t_release < 0.0 && v.fc->mode() != FlightMode::escape) t_release = v.t_s() - t0;
    moved = std::fmax(moved, c.sign * (coord(v, c.axis) - start[c.axis]));
    for (int a = 0; a < 3; ++a)
      if (a != c.axis) worst_other = std::fmax(worst_other, std::fabs(coord(v, a) - start[a]));
  }
  EXPECT_GT(t_release, p.escape_min_hold_ms * 1e-3 - 0.1);
  EXPECT_LT(t_release, p.escape_min_hold_ms * 1e-3 + 0.2);
  EXPECT_GT(moved, 0.35) << "did not move far enough along the commanded axis";
  EXPECT_LT(worst_other, 0.12) << "moved along another axis";
  EXPECT_EQ(v.fc->commands().stats().escapes_started, 1u);

  // The hover leg goes on where the escape left the vehicle: it stays on the
  // escaped side, settles there, and keeps the other two coordinates. It
  // brakes and holds where it stopped, so it does not fly back from the
  // farthest point (holding the escape's end point, it flew 0.55 m back).
  double farthest = moved, back = 0.0;
  for (int i = 0; i < 300; ++i) {
    v.run_for_s(0.01);
    const double d = c.sign * (coord(v, c.axis) - start[c.axis]);
    farthest = std::fmax(farthest, d);
    back = std::fmax(back, farthest - d);
  }
  EXPECT_LT(back, 0.1) << "flew back toward the old spot after the escape";
  EXPECT_EQ(v.fc->mode(), FlightMode::hover);
  const double settled = coord(v, c.axis);
  EXPECT_GT(c.sign * (settled - start[c.axis]), 0.30) << "went back toward the old spot";
  v.run_for_s(5.0);
  EXPECT_NEAR(coord(v, c.axis), settled, 0.05) << "did not hold the spot the escape ended at";
  for (int a = 0; a < 3; ++a) {
    if (a == c.axis) continue;
    EXPECT_NEAR(coord(v, a), start[a], 0.12) << "axis " << a;
  }
  std::printf("escape %d: moved %.2f m, released after %.2f s, others within %.2f m, back %.3f m\n",
              static_cast<int>(c.command), moved, t_release, worst_other, back);
}

INSTANTIATE_TEST_SUITE_P(Algorithm1, ClosedLoopEscape,
                         ::testing::Values(Case{EscapeCommand::right, 1, -1.0}, Case{EscapeCommand::left, 1, +1.0},
                                           Case{EscapeCommand::up, 2, +1.0}, Case{EscapeCommand::down, 2, -1.0}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           switch (i.param.command) {
                             case EscapeCommand::right: return "right";
                             case EscapeCommand::left: return "left";
                             case EscapeCommand::up: return "up";
                             case EscapeCommand::down: return "down";
                             default: return "none";
                           }
                         });

TEST(ClosedLoopEscapeCruise, EscapeDuringForwardFlightStopsForwardMotionThenResumesIt) {
  fc::Params p;
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 2.0f});
  m.add({LegKind::hold_velocity, 0.5f, 0.0f, 20.0f});
  SimVehicle v(p, m);
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::cruise; }, 20.0));
  v.run_for_s(4.0);
  const double y0 = v.quad.position.y;
  v.detector.collision = true;
  v.detector.escape = EscapeCommand::right;
  v.run_for_s(1.0);
  v.detector.collision = false;
  EXPECT_EQ(v.fc->mode(), FlightMode::escape);
  EXPECT_LT(v.quad.velocity.y, -0.3);           // going right (body -y; heading 0)
  EXPECT_LT(std::fabs(v.quad.velocity.x), 0.2);  // forward motion stopped: Algorithm 1 sets only y
  v.run_for_s(5.0);
  EXPECT_EQ(v.fc->mode(), FlightMode::cruise);
  EXPECT_NEAR(v.quad.velocity.x, 0.5, 0.05);    // the mission's speed again
  EXPECT_LT(v.quad.position.y, y0 - 0.3);        // a hold-speed leg keeps the new track
}

TEST(ClosedLoopEscapeHeading, BodyFrameEscapeIsTurnedByTheHeading) {
  // Standing yawed by +90 deg: body y (left) is world -x, so "right" (body -y) is world +x.
  fc::Params p;
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 40.0f});
  SimVehicle v(p, m, 1, [](SimVehicle& s) { s.quad.attitude = {std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}; });
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::hover; }, 20.0));
  v.run_for_s(2.0);
  const double x0 = v.quad.position.x, y0 = v.quad.position.y;
  v.detector.collision = true;
  v.detector.escape = EscapeCommand::right;
  v.run_for_s(1.0);
  EXPECT_GT(v.quad.position.x - x0, 0.12);
  EXPECT_LT(std::fabs(v.quad.position.y - y0), 0.03);
}

// From a hover, `command` confirmed for `seconds`: the lowest and highest
// heights flown meanwhile.
struct HeightSpan {
  double lowest_m = 1e9, highest_m = -1e9;
};
HeightSpan escape_for(SimVehicle& v, EscapeCommand command, double seconds) {
  HeightSpan span;
  EXPECT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::hover; }, 20.0));
  v.detector.collision = true;
  v.detector.escape = command;
  for (int i = 0; i < static_cast<int>(seconds * 100.0 + 0.5); ++i) {
    v.run_for_s(0.01);
    span.lowest_m = std::fmin(span.lowest_m, v.quad.position.z);
    span.highest_m = std::fmax(span.highest_m, v.quad.position.z);
  }
  return span;
}

fc::mission::Mission long_hover() {
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 40.0f});
  return m;
}

TEST(ClosedLoopEscapeFloor, EscapingDownStopsAboveTheFloor) {
  fc::Params p;
  SimVehicle v(p, long_hover());
  const HeightSpan span = escape_for(v, EscapeCommand::down, 4.0);
  EXPECT_EQ(v.fc->mode(), FlightMode::escape);
  EXPECT_GT(span.lowest_m, p.escape_min_height_m - 0.03);
  EXPECT_NEAR(v.quad.position.z, p.escape_min_height_m, 0.05);
}

// The vehicle's own climb-out looms in the camera: escapes confirmed in the
// first escape_refractory_ms of the flight phase, and as long after an escape,
// are ignored (and counted).
TEST(ClosedLoopEscapeRefractory, EscapesAreIgnoredRightAfterTakeOffAndAfterAnEscape) {
  fc::Params p;
  SimVehicle v(p, long_hover());
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::hover; }, 20.0));
  v.detector.collision = true;
  v.detector.escape = EscapeCommand::right;
  const double t0 = v.t_s();
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::escape; }, 2.0));
  EXPECT_NEAR(v.t_s() - t0, p.escape_refractory_ms * 1e-3, 0.05);
  v.run_for_s(0.3);
  v.detector.collision = false;
  v.detector.escape = EscapeCommand::none;
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() != FlightMode::escape; }, 2.0));
  // A new confirmation within the refractory time is not acted on ...
  v.run_for_s(0.2);
  v.detector.collision = true;
  v.detector.escape = EscapeCommand::left;
  v.run_for_s(0.3);
  EXPECT_EQ(v.fc->mode(), FlightMode::hover);
  // ... one that lasts beyond it is.
  EXPECT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::escape; }, 1.0));
}

// A confirmation that ends within the refractory time is not flown when the
// time ends, although the demand it left is still held (escape_min_hold_ms
// outlasts it): that detection was made during the very time the refractory
// time ignores. Before, the FC flew it as soon as the time ended.
TEST(ClosedLoopEscapeRefractory, AConfirmationThatEndedInTheRefractoryTimeIsNotFlownAfterIt) {
  fc::Params p;
  ASSERT_GT(p.escape_min_hold_ms, 500.0f) << "the demand must outlast the refractory time for this test";
  SimVehicle v(p, long_hover());
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::hover; }, 20.0));
  // A brief confirmation near the end of the refractory time ...
  v.run_for_s(p.escape_refractory_ms * 1e-3 - 0.3);
  v.detector.collision = true;
  v.detector.escape = EscapeCommand::up;
  v.run_for_s(0.1);
  v.detector.collision = false;
  v.detector.escape = EscapeCommand::none;
  // ... is still held when the time ends, and must not start an escape.
  double highest = v.quad.position.z;
  const double z0 = highest;
  const double until = v.t_s() + p.escape_min_hold_ms * 1e-3;
  while (v.t_s() < until) {
    v.run_for_s(0.01);
    ASSERT_NE(v.fc->mode(), FlightMode::escape) << "at t=" << v.t_s();
    highest = std::fmax(highest, v.quad.position.z);
  }
  EXPECT_LT(highest - z0, 0.05);
  // A new confirmation after the time is flown at once.
  v.detector.collision = true;
  v.detector.escape = EscapeCommand::up;
  EXPECT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::escape; }, 0.1));
}

// An escape up stops at escape_max_height_m (indoors the ceiling is an obstacle too).
TEST(ClosedLoopEscapeCeiling, EscapingUpStopsBelowTheMaxHeight) {
  fc::Params p;
  SimVehicle v(p, long_hover());
  const HeightSpan span = escape_for(v, EscapeCommand::up, 6.0);
  EXPECT_EQ(v.fc->mode(), FlightMode::escape);
  EXPECT_LT(span.highest_m, p.escape_max_height_m + 0.05);
  EXPECT_NEAR(v.quad.position.z, p.escape_max_height_m, 0.05);
}

}  // namespace

// How fast the first tenths of a second of an escape go: the detector
// confirms 0.5-0.9 s before contact, and the vehicle needs its half-width plus
// the object's overlap plus a margin sideways in that time. The escape's own
// attitude gain and rate limit (escape_att_kp, escape_rate_max_radps) tilt the
// vehicle in about a tenth of a second; att_kp's 0.2 s time constant took most
// of the warning time.
TEST(ClosedLoopEscapeResponse, SideStepWithinTheWarningTime) {
  fc::Params p;
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 40.0f});
  SimVehicle v(p, m);
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::hover; }, 20.0));
  v.run_for_s(2.0);
  const double y0 = v.quad.position.y, z0 = v.quad.position.z;
  v.detector.collision = true;
  v.detector.escape = EscapeCommand::right;
  const double t0 = v.t_s();
  double at[3] = {0, 0, 0};
  const double marks[3] = {0.3, 0.5, 0.7};
  double peak_rate = 0.0, worst_z = 0.0;
  for (int i = 0; i < 3; ++i) {
    while (v.t_s() < t0 + marks[i]) {
      v.run_for_s(0.002);
      peak_rate = std::fmax(peak_rate, std::fabs(v.quad.rate.x));
      worst_z = std::fmax(worst_z, std::fabs(v.quad.position.z - z0));
    }
    at[i] = y0 - v.quad.position.y;
  }
  std::printf("side-step: %.3f m at 0.3 s, %.3f m at 0.5 s, %.3f m at 0.7 s; peak roll rate %.2f rad/s, "
              "height within %.3f m\n",
              at[0], at[1], at[2], peak_rate, worst_z);
  // Measured 0.32 m at 0.5 s (0.135 m with the cruise's attitude loop and no
  // feed-forward); at 0.7 s no more than speed0 allows after the ramp.
  EXPECT_GT(at[1], 0.25) << "too slow off the mark";
  EXPECT_GT(at[2], 0.45);
  EXPECT_LT(at[2], 0.75) << "overshot Algorithm 1's speed";
  EXPECT_LE(peak_rate, p.escape_rate_max_radps * 1.2);
  EXPECT_LT(worst_z, 0.05) << "lost height while tilting";
}

// The vertical escapes of the hovering test get the least warning (0.25-0.35 s
// from the command to the closest approach): the climb loop's own gain, limit
// and speed (escape_climb_kp, escape_climb_accel_max_mps2, escape_climb_rate_mps).
TEST(ClosedLoopEscapeResponse, DropAndClimbWithinTheWarningTime) {
  for (const EscapeCommand cmd : {EscapeCommand::down, EscapeCommand::up}) {
    fc::Params p;
    fc::mission::Mission m;
    m.add({LegKind::hover, 0.0f, 0.0f, 40.0f});
    SimVehicle v(p, m);
    ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::hover; }, 20.0));
    v.run_for_s(2.0);
    const double z0 = v.quad.position.z;
    v.detector.collision = true;
    v.detector.escape = cmd;
    v.run_for_s(0.3);
    const double at_03 = std::fabs(v.quad.position.z - z0);
    double peak_v = 0.0;
    const double t0 = v.t_s();
    while (v.t_s() < t0 + 0.5) {
      v.run_for_s(0.002);
      peak_v = std::fmax(peak_v, std::fabs(v.quad.velocity.z));
    }
    std::printf("escape %s: %.3f m in 0.3 s, peak vertical speed %.2f m/s\n",
                cmd == EscapeCommand::down ? "down" : "up", at_03, peak_v);
    EXPECT_GT(at_03, 0.16);  // measured 0.20 (down), 0.21 (up)
    EXPECT_LT(peak_v, p.escape_climb_rate_mps * 1.25) << "overshot the escape's climb rate";
  }
}
