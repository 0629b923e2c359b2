// The estimator's ranger innovation gate: an object passing under the
// vehicle is not the floor coming up; a lasting new level is.
#include <gtest/gtest.h>

#include "fc/estimation/estimator.hpp"

namespace {

using fc::drivers::ImuSample;
using fc::drivers::RangeSample;

struct StillVehicle {
  fc::Params p;
  fc::estimation::Estimator est{p};
  hal::TimeUs now_us = 0;
  ImuSample still{{0.0f, 0.0f, 9.80665f}, {0.0f, 0.0f, 0.0f}, 25.0f};

  StillVehicle() { est.reset(still); }
  // dt_s of IMU at 500 Hz, a range reading every 50 ms (the SRF02's cycle).
  void run(float range_m, float dt_s) {
    for (int i = 0; i < static_cast<int>(dt_s * 500.0f + 0.5f); ++i) {
      est.on_imu(still, 0.002f);
      now_us += 2000;
      if (now_us % 50000 == 0) est.on_range(RangeSample{range_m, now_us});
    }
  }
};

TEST(EstimatorRangerGate, AnObjectPassingUnderneathDoesNotMoveTheHeight) {
  StillVehicle v;
  v.run(1.0f, 3.0f);
  ASSERT_NEAR(v.est.state().height_m, 1.0f, 0.02f);
  v.run(0.35f, 0.8f);  // a 0.65 m box under the vehicle for 0.8 s
  EXPECT_NEAR(v.est.state().height_m, 1.0f, 0.05f);
  EXPECT_GT(v.est.ranger_rejected(), 10u);
  v.run(1.0f, 1.0f);
  EXPECT_NEAR(v.est.state().height_m, 1.0f, 0.05f);
}

TEST(EstimatorRangerGate, ALastingNewFloorLevelIsTakenAfterTheRelockTime) {
  StillVehicle v;
  v.run(1.0f, 3.0f);
  v.run(0.4f, v.p.ranger_relock_ms * 1e-3f + 2.0f);  // flying on over a table
  EXPECT_NEAR(v.est.state().height_m, 0.4f, 0.05f);
}

}  // namespace
