// Kinematic intruders follow their paths and push the vehicle.
#include <gtest/gtest.h>

#include "rig/world/path.hpp"
#include "test_worlds.hpp"

namespace rig::world {
namespace {
using namespace testing;

const SceneObject& find(const Scene& s, const std::string& name) {
  for (const auto& o : s.objects)
    if (o.name == name) return o;
  throw std::runtime_error("no object " + name);
}

TEST(WorldIntruder, PathIsPiecewiseLinearAndHolds) {
  PathSpec p;
  p.waypoints = {{1.0, {0, 0, 1}}, {2.0, {2, 0, 1}}, {4.0, {2, 2, 1}}};
  EXPECT_NEAR((position_at(p, 0.0) - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((position_at(p, 1.5) - Eigen::Vector3d(1, 0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((position_at(p, 3.0) - Eigen::Vector3d(2, 1, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((position_at(p, 9.0) - Eigen::Vector3d(2, 2, 1)).norm(), 0.0, 1e-12);
  const PathSpec v = PathSpec::constant_velocity({0, 3, 1}, {0, -1, 0}, 0.5, 2.5);
  EXPECT_NEAR((position_at(v, 1.5) - Eigen::Vector3d(0, 2, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((position_at(v, 5.0) - Eigen::Vector3d(0, 1, 1)).norm(), 0.0, 1e-12);
}

TEST(WorldIntruder, BodyInTheWorldFollowsItsPath) {
  WorldSpec s = hover_spec();
  IntruderSpec in;
  in.name = "ball";
  in.size_m = {0.3, 0.3, 0.3};
  in.path.waypoints = {{0.0, {2, 2, 1}}, {1.0, {2, 0, 1}}};
  s.intruders.push_back(in);
  World w(s);
  hold_hover(w);
  run_for(w, 0.5);
  EXPECT_NEAR((find(w.scene(), "ball").position_m - Eigen::Vector3d(2, 1, 1)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(find(w.scene(), "ball").size_m.x(), 0.3, 1e-12);
  run_for(w, 1.0);
  EXPECT_NEAR((find(w.scene(), "ball").position_m - Eigen::Vector3d(2, 0, 1)).norm(), 0.0, 1e-9);
  // Closest pass: 2 - 0.15 - 0.22 in x once it stands at (2, 0).
  EXPECT_NEAR(w.min_clearance_m(), 2.0 - 0.15 - 0.22, 1e-6);
  EXPECT_TRUE(w.collisions().empty());
}

TEST(WorldIntruder, PushedFromTheLeftItHitsAndShovesTheVehicle) {
  WorldSpec s = hover_spec();
  IntruderSpec in;
  in.name = "pusher";
  in.size_m = {0.4, 0.4, 0.4};
  // From the vehicle's left (+y), at 1 m/s, passing through where it hovers.
  in.path = PathSpec::constant_velocity({0, 1.5, 1}, {0, -1, 0}, 0.0, 2.0);
  s.intruders.push_back(in);
  World w(s);
  hold_hover(w);
  run_for(w, 1.5);
  ASSERT_FALSE(w.collisions().empty());
  const CollisionEvent& e = w.collisions().front();
  EXPECT_EQ(e.object, "pusher");
  EXPECT_EQ(e.role, ObjectRole::intruder);
  // Touches when its face (y - 0.2) meets the hull's (y = 0.22): at t = (1.5 - 0.42) / 1.
  EXPECT_NEAR(e.time_s, 1.08, 0.01);
  EXPECT_NEAR(e.approach_speed_mps, 1.0, 0.05);
  EXPECT_LT(w.true_state().velocity_mps.y(), -0.5);  // shoved right (-y)
}

}  // namespace
}  // namespace rig::world
