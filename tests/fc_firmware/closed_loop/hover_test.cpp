// Closed loop on the rigid-body model: boot, arm, take off, hover.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "helpers/sim_vehicle.hpp"

namespace {

using fc::mission::LegKind;
using fc_test::SimVehicle;

fc::mission::Mission hover_mission(float seconds) {
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, seconds});
  return m;
}

bool in_legs(const SimVehicle& v) { return v.fc->sequencer().phase() == fc::mission::Phase::legs; }

TEST(ClosedLoopHover, TakesOffAndHoldsHeightWithin5cm) {
  fc::Params p;
  SimVehicle v(p, hover_mission(30.0f));
  ASSERT_TRUE(v.run_until([&] { return in_legs(v); }, 15.0))
      << "never finished take-off: phase " << static_cast<int>(v.fc->sequencer().phase()) << " flags "
      << v.fc->failsafe().flags << " z " << v.quad.position.z;
  v.run_for_s(3.0);  // let the integrators settle
  double worst_dz = 0.0, worst_drift = 0.0;
  const double x0 = v.quad.position.x, y0 = v.quad.position.y;
  for (int i = 0; i < 1000; ++i) {  // 10 s, checked every 10 ms
    v.run_for_s(0.01);
    worst_dz = std::fmax(worst_dz, std::fabs(v.quad.position.z - p.takeoff_height_m));
    worst_drift = std::fmax(worst_drift, std::hypot(v.quad.position.x - x0, v.quad.position.y - y0));
  }
  EXPECT_LT(worst_dz, 0.05);
  EXPECT_LT(worst_drift, 0.25);
  EXPECT_EQ(v.fc->mode(), protocols::FlightMode::hover);
  EXPECT_EQ(v.fc->overruns(), 0u);
  std::printf("hover: worst height error %.3f m, worst horizontal drift %.3f m\n", worst_dz, worst_drift);
}

}  // namespace
