// Closed loop: a forward-velocity step from hover settles without oscillating.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "helpers/sim_vehicle.hpp"

namespace {

using fc::mission::LegKind;
using fc_test::SimVehicle;

TEST(ClosedLoopVelocity, ForwardStepSettlesWithoutOscillation) {
  fc::Params p;
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 3.0f});
  m.add({LegKind::hold_velocity, 0.5f, 0.0f, 10.0f});
  SimVehicle v(p, m);
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == protocols::FlightMode::cruise; }, 20.0));
  const double t0 = v.t_s();
  double peak = 0.0, worst_late = 0.0, worst_lateral = 0.0, worst_dz = 0.0;
  double t_90 = -1.0;
  int sign_changes = 0;
  double last_err = -1.0;
  while (v.t_s() < t0 + 8.0) {
    v.run_for_s(0.01);
    const double vx = v.quad.velocity.x, t = v.t_s() - t0;
    peak = std::fmax(peak, vx);
    if (t_90 < 0.0 && vx >= 0.45) t_90 = t;
    if (t > 4.0) worst_late = std::fmax(worst_late, std::fabs(vx - 0.5));
    worst_lateral = std::fmax(worst_lateral, std::fabs(v.quad.velocity.y));
    worst_dz = std::fmax(worst_dz, std::fabs(v.quad.position.z - p.takeoff_height_m));
    const double err = vx - 0.5;
    if (t > 0.5 && std::fabs(err) > 0.01 && last_err * err < 0.0) ++sign_changes;
    if (std::fabs(err) > 0.01) last_err = err;
  }
  std::printf("velocity step: 90%% at %.2f s, peak %.3f m/s, late error %.3f m/s, %d crossings\n", t_90, peak,
              worst_late, sign_changes);
  EXPECT_GT(t_90, 0.3);   // a physical vehicle cannot jump
  EXPECT_LT(t_90, 3.0);
  EXPECT_LT(peak, 0.5 * 1.10);  // overshoot under 10 %
  EXPECT_LT(worst_late, 0.03);
  EXPECT_LE(sign_changes, 1);   // no oscillation about the target
  EXPECT_LT(worst_lateral, 0.05);
  EXPECT_LT(worst_dz, 0.05);
}

}  // namespace
