// Collision events: what counts as one, and when.
#include <gtest/gtest.h>

#include "test_worlds.hpp"

namespace rig::world {
namespace {
using namespace testing;

WorldSpec flight_past(double box_y_m) {
  WorldSpec s = hover_spec();
  s.start.velocity_mps = {1.5, 0.0, 0.0};
  s.obstacles.push_back(box("crate", {1.5, box_y_m, 1.0}, {0.5, 0.5, 0.5}));
  return s;
}

TEST(WorldContacts, FlyingIntoABoxIsACollision) {
  World w(flight_past(0.0));
  hold_hover(w);
  run_for(w, 2.0);
  ASSERT_FALSE(w.collisions().empty());
  const CollisionEvent& e = w.collisions().front();
  EXPECT_EQ(e.object, "crate");
  EXPECT_EQ(e.role, ObjectRole::obstacle);
  // The hull's front face (x + 0.22) meets the crate's face at x = 1.25.
  EXPECT_NEAR(e.point_m.x(), 1.25, 0.01);
  EXPECT_GT(e.time_s, 0.5);
  EXPECT_LT(e.time_s, 1.0);
  EXPECT_GT(e.approach_speed_mps, 0.8);
  EXPECT_LT(e.approach_speed_mps, 1.5);
  EXPECT_LE(w.min_clearance_m(), 0.0);
  // The vehicle did not pass through.
  EXPECT_LT(w.true_state().position_m.x(), 1.5);
}

TEST(WorldContacts, PassingBesideABoxIsNoCollision) {
  World w(flight_past(0.8));
  hold_hover(w);
  run_for(w, 3.0);
  EXPECT_TRUE(w.collisions().empty());
  EXPECT_GT(w.true_state().position_m.x(), 2.0);  // really went past it
  // Closest approach side by side: 0.8 - 0.25 (crate) - 0.22 (hull).
  EXPECT_NEAR(w.min_clearance_m(), 0.33, 1e-4);
}

TEST(WorldContacts, HittingAWallIsACollision) {
  WorldSpec s = hover_spec();
  s.start.position_m = {4.0, 0.0, 1.0};
  s.start.velocity_mps = {1.0, 0.0, 0.0};
  World w(s);
  hold_hover(w);
  run_for(w, 2.0);
  ASSERT_FALSE(w.collisions().empty());
  EXPECT_EQ(w.collisions().front().object, "wall_east");
  EXPECT_EQ(w.collisions().front().role, ObjectRole::wall);
}

TEST(WorldContacts, HardFloorImpactIsReportedGentleLandingIsNot) {
  WorldSpec hard = hover_spec();  // dropped from 1 m: ~4 m/s at the floor
  World w(hard);
  run_for(w, 1.0);
  ASSERT_EQ(w.collisions().size(), 1u);
  EXPECT_EQ(w.collisions().front().role, ObjectRole::floor);
  EXPECT_GT(w.collisions().front().approach_speed_mps, 3.5);
  EXPECT_NEAR(w.true_state().height_above_floor_m, 0.05, 0.005);  // resting on the hull

  WorldSpec gentle = hover_spec();
  gentle.start.position_m = {0, 0, 0.06};  // 1 cm above the floor: 0.44 m/s at touch-down
  World g(gentle);
  run_for(g, 1.0);
  EXPECT_TRUE(g.collisions().empty());
  EXPECT_NEAR(g.true_state().height_above_floor_m, 0.05, 0.005);
  // Resting level on the floor, the accelerometer reads +g.
  EXPECT_NEAR(g.true_state().specific_force_body_mps2.z(), 9.80665, 0.05);
}

}  // namespace
}  // namespace rig::world
