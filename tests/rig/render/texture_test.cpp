// Surface patterns are pure functions of the surface coordinates.
#include <gtest/gtest.h>

#include "rig/render/texture.hpp"

namespace rig::render {
namespace {
using world::TexturePattern;
using world::TextureSpec;

TEST(Texture, CheckerAlternatesEveryScale) {
  const TextureSpec t{TexturePattern::checker, 0.5, 0.1, 0.9, 1};
  EXPECT_NEAR(albedo(t, 0.25, 0.25), 0.9, 1e-12);
  EXPECT_NEAR(albedo(t, 0.75, 0.25), 0.1, 1e-12);
  EXPECT_NEAR(albedo(t, 0.75, 0.75), 0.9, 1e-12);
  EXPECT_NEAR(albedo(t, -0.25, 0.25), 0.1, 1e-12);
}

TEST(Texture, StripesVaryAlongTheFirstAxisOnly) {
  const TextureSpec t{TexturePattern::stripes, 0.1, 0.2, 0.8, 1};
  EXPECT_NEAR(albedo(t, 0.05, 0.0), 0.8, 1e-12);
  EXPECT_NEAR(albedo(t, 0.15, 0.0), 0.2, 1e-12);
  EXPECT_NEAR(albedo(t, 0.15, 7.3), 0.2, 1e-12);
}

TEST(Texture, NoiseIsSeededBoundedAndVaries) {
  const TextureSpec a{TexturePattern::noise, 0.2, 0.1, 0.9, 5};
  TextureSpec b = a;
  b.seed = 6;
  double lo = 1, hi = 0, diff = 0;
  for (int i = 0; i < 200; ++i) {
    const double u = i * 0.037, v = i * 0.021;
    const double x = albedo(a, u, v);
    EXPECT_EQ(x, albedo(a, u, v));
    lo = std::min(lo, x), hi = std::max(hi, x);
    diff += std::abs(x - albedo(b, u, v));
  }
  EXPECT_GE(lo, 0.1);
  EXPECT_LE(hi, 0.9);
  EXPECT_GT(hi - lo, 0.4);
  EXPECT_GT(diff / 200, 0.05);
}

TEST(Texture, BricksHaveMortarLines) {
  const TextureSpec t{TexturePattern::bricks, 0.1, 0.3, 0.9, 1};
  EXPECT_NEAR(albedo(t, 0.05, 0.005), 0.3, 1e-12);  // bed joint at the bottom of a row
  EXPECT_NEAR(albedo(t, 0.1, 0.05), 0.9, 1e-12);    // middle of a brick
}

}  // namespace
}  // namespace rig::render
