// The same spec and the same inputs give bit-identical states.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "test_worlds.hpp"

namespace rig::world {
namespace {
using namespace testing;

WorldSpec busy_spec() {
  WorldSpec s = hover_spec();
  s.start.velocity_mps = {1.0, 0.2, 0.0};
  s.obstacles.push_back(box("crate", {1.6, 0.1, 1.0}, {0.4, 0.4, 0.6}));
  ObstacleSpec pole = box("pole", {-1.0, 1.0, 1.5}, {0.1, 0.1, 3.0});
  pole.shape = ShapeKind::cylinder;
  s.obstacles.push_back(pole);
  IntruderSpec in;
  in.name = "pusher";
  in.size_m = {0.3, 0.3, 0.3};
  in.path = PathSpec::constant_velocity({0.5, 2.0, 1.0}, {0.0, -1.5, 0.0}, 0.2, 2.0);
  s.intruders.push_back(in);
  return s;
}

std::vector<double> fly(const WorldSpec& s) {
  World w(s);
  std::vector<double> trace;
  for (int i = 0; i < 2500; ++i) {
    // A wobbling command so that rotation, contacts and the motor lag all take part.
    const double base = 640.0 + 40.0 * std::sin(i * 0.01);
    w.set_rotor_speed_commands({base, base + 5.0, base - 5.0, base});
    w.step();
    const TrueState t = w.true_state();
    trace.insert(trace.end(), {t.position_m.x(), t.position_m.y(), t.position_m.z(), t.attitude.w(),
                               t.attitude.x(), t.attitude.y(), t.attitude.z(), t.velocity_mps.x(),
                               t.angular_rate_body_rad_s.z(), t.specific_force_body_mps2.x(), w.clearance_m()});
  }
  trace.push_back(static_cast<double>(w.collisions().size()));
  return trace;
}

TEST(WorldDeterminism, TwoRunsAreBitIdentical) {
  const auto a = fly(busy_spec());
  const auto b = fly(busy_spec());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_GT(a.back(), 0.0);  // the run did touch something, so contacts were exercised
}

}  // namespace
}  // namespace rig::world
