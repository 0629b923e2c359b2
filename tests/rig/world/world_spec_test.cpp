// validate(WorldSpec): every problem named by its field.
#include <gtest/gtest.h>

#include <stdexcept>

#include "test_worlds.hpp"

namespace rig::world {
namespace {
using namespace testing;

bool has(const std::vector<std::string>& v, const std::string& prefix) {
  for (const auto& s : v)
    if (s.rfind(prefix, 0) == 0) return true;
  return false;
}

TEST(WorldSpecValidate, DefaultHoverSpecIsValid) { EXPECT_TRUE(validate(hover_spec()).empty()); }

TEST(WorldSpecValidate, NamesEachBadField) {
  WorldSpec s = hover_spec();
  s.obstacles.push_back(box("a", {1, 0, 1}, {0.2, 0.2, 0.2}));
  s.obstacles.push_back(box("a", {2, 0, 1}, {0.2, -0.2, 0.2}));
  ObstacleSpec pole = box("pole", {1, 1, 1}, {0.2, 0.3, 2.0});
  pole.shape = ShapeKind::cylinder;
  s.obstacles.push_back(pole);
  IntruderSpec in;
  in.name = "floor";
  in.path.waypoints = {{1.0, {0, 0, 1}}, {1.0, {1, 0, 1}}};
  s.intruders.push_back(in);
  s.start.position_m = {6.0, 0.0, 1.0};
  const auto p = validate(s);
  EXPECT_TRUE(has(p, "obstacles[1].name: 'a' is used twice"));
  EXPECT_TRUE(has(p, "obstacles[1].size_m[1]: -0.2 is outside"));
  EXPECT_TRUE(has(p, "obstacles[2].size_m: a cylinder needs equal x and y"));
  EXPECT_TRUE(has(p, "intruders[0].name: 'floor' is used twice"));
  EXPECT_TRUE(has(p, "intruders[0].path[1].t_s: times along a path must increase"));
  EXPECT_TRUE(has(p, "start.position_m"));
  EXPECT_THROW(World{s}, std::invalid_argument);
}

TEST(WorldSpecValidate, TextureNamesRoundTrip) {
  for (const char* n : {"plain", "checker", "stripes", "noise", "bricks"}) {
    TexturePattern p{};
    ASSERT_TRUE(texture_pattern_from_name(n, p)) << n;
    EXPECT_STREQ(texture_pattern_name(p), n);
  }
  TexturePattern p{};
  EXPECT_FALSE(texture_pattern_from_name("plaid", p));
}

}  // namespace
}  // namespace rig::world
