// min_clearance_m against hand computations.
#include <gtest/gtest.h>

#include <cmath>

#include "test_worlds.hpp"

namespace rig::world {
namespace {
using namespace testing;

// Vehicle hull: 0.44 x 0.44 x 0.10 m centred at (0, 0, 1).
TEST(WorldClearance, FaceToFaceBox) {
  WorldSpec s = hover_spec();
  s.obstacles.push_back(box("ahead", {1.0, 0.0, 1.0}, {0.4, 0.4, 0.4}));
  World w(s);
  EXPECT_NEAR(w.clearance_m(), 1.0 - 0.2 - 0.22, 1e-6);
  EXPECT_NEAR(w.min_clearance_m(), 0.58, 1e-6);
}

TEST(WorldClearance, EdgeToEdgeBox) {
  WorldSpec s = hover_spec();
  // Overlapping in z; closest features are the vertical edges.
  s.obstacles.push_back(box("diagonal", {1.0, 0.5, 1.2}, {0.4, 0.4, 0.4}));
  World w(s);
  const double dx = 1.0 - 0.2 - 0.22, dy = 0.5 - 0.2 - 0.22;
  // Edges rounded by the 1 mm collision margin: within (1 - 1/sqrt2) * 2 mm.
  EXPECT_NEAR(w.clearance_m(), std::hypot(dx, dy), 1e-3);
}

TEST(WorldClearance, HangingPanelAbove) {
  WorldSpec s = hover_spec();
  s.obstacles.push_back(box("panel", {0.0, 0.0, 1.5}, {1.0, 1.0, 0.02}));
  World w(s);
  EXPECT_NEAR(w.clearance_m(), 1.5 - 0.01 - 1.05, 1e-6);
}

TEST(WorldClearance, PoleIsACylinder) {
  WorldSpec s = hover_spec();
  ObstacleSpec pole = box("pole", {1.0, 0.0, 1.0}, {0.2, 0.2, 2.0});
  pole.shape = ShapeKind::cylinder;
  s.obstacles.push_back(pole);
  World w(s);
  EXPECT_NEAR(w.clearance_m(), 1.0 - 0.1 - 0.22, 1e-4);
  // Diagonally off: the hull's vertical edge is the closest feature.
  WorldSpec d = hover_spec();
  pole.center_m = {1.0, 1.0, 1.0};
  d.obstacles.push_back(pole);
  World w2(d);
  // From the hull's corner (0.22, 0.22) to the pole's axis, minus the radius.
  EXPECT_NEAR(w2.clearance_m(), std::hypot(0.78, 0.78) - 0.1, 2e-3);
}

TEST(WorldClearance, MinimumIsTheClosestOfAllAndKeptOverTime) {
  WorldSpec s = hover_spec();
  s.obstacles.push_back(box("far", {3.0, 0.0, 1.0}, {0.4, 0.4, 0.4}));
  s.obstacles.push_back(box("near", {0.0, -1.0, 1.0}, {0.4, 0.4, 0.4}));
  s.start.velocity_mps = {0.0, 1.0, 0.0};  // drifts away from "near"
  World w(s);
  hold_hover(w);
  EXPECT_NEAR(w.min_clearance_m(), 1.0 - 0.2 - 0.22, 1e-6);
  run_for(w, 0.5);
  EXPECT_GT(w.clearance_m(), 0.8);
  EXPECT_NEAR(w.min_clearance_m(), 0.58, 1e-6);
  ASSERT_EQ(w.clearances().size(), 2u);
  EXPECT_EQ(w.clearances()[1].name, "near");
  EXPECT_NEAR(w.clearances()[1].min_m, 0.58, 1e-6);
  EXPECT_NEAR(w.clearances()[1].time_s, 0.0, 1e-12);
  EXPECT_NEAR(w.clearances()[0].min_m, 3.0 - 0.2 - 0.22, 1e-6);
}

TEST(WorldClearance, SpinningHullSweepsItsCornerPastAWall) {
  // Yawing in place beside a box face at x = 0.5: the hull's half-width
  // faces it at first (0.5 - 0.22), its corner (radius 0.22 sqrt 2) at 45 deg.
  WorldSpec s = hover_spec();
  s.vehicle.rotational_drag_nm_s_per_rad.setZero();
  s.obstacles.push_back(box("slab", {0.75, 0.0, 1.0}, {0.5, 2.0, 1.0}));
  s.obstacles.push_back(box("far1", {-3.0, 2.0, 1.0}, {0.3, 0.3, 0.3}));
  s.obstacles.push_back(box("far2", {3.0, -2.0, 1.0}, {0.3, 0.3, 0.3}));
  World w(s);
  EXPECT_NEAR(w.clearance_m(), 0.28, 1e-6);
  const double h = hover_thrust(s);
  w.set_rotor_thrusts({h - 0.2, h - 0.2, h + 0.2, h + 0.2});
  double yaw = 0.0;
  while (yaw < 1.0) {
    w.step();
    const Eigen::Vector3d nose = w.true_state().attitude * Eigen::Vector3d::UnitX();
    yaw = std::atan2(nose.y(), nose.x());
  }
  // Corners rounded by the 1 mm margin: (1 - 1/sqrt2) mm less reach.
  EXPECT_NEAR(w.min_clearance_m(), 0.5 - 0.22 * std::sqrt(2.0), 1.5e-3);
  EXPECT_NEAR(w.clearances()[0].min_m, w.min_clearance_m(), 1e-12);
  // far1's nearest corner is at (-2.85, 1.85); a hull corner swings to point at it on the way.
  EXPECT_NEAR(w.clearances()[1].min_m, std::hypot(2.85, 1.85) - 0.22 * std::sqrt(2.0), 1.5e-3);
  // At the end (yaw 1 rad) the nearest corner is 1 - pi/4 rad off the slab's normal.
  EXPECT_NEAR(w.clearance_m(), 0.5 - 0.22 * std::sqrt(2.0) * std::cos(yaw - M_PI / 4), 1.5e-3);
  EXPECT_GT(w.clearance_m(), w.min_clearance_m() + 0.005);
}

TEST(WorldClearance, InfiniteWithNothingAround) {
  World w(hover_spec());
  EXPECT_TRUE(std::isinf(w.min_clearance_m()));
}

}  // namespace
}  // namespace rig::world
