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

TEST(WorldClearance, InfiniteWithNothingAround) {
  World w(hover_spec());
  EXPECT_TRUE(std::isinf(w.min_clearance_m()));
}

}  // namespace
}  // namespace rig::world
