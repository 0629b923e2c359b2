// Surface patterns are pure functions of the surface coordinates.
#include <gtest/gtest.h>

#include "rig/render/texture.hpp"

#include <cmath>
#include <cstring>
#include <random>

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

// The renderer samples through TextureSampler, which avoids albedo()'s
// divisions where it can prove the answer unchanged; every image depends on
// it giving exactly albedo()'s bits, above all next to cell edges (where it
// must fall back to dividing) and at scales 1/scale_m does not represent.
TEST(Texture, SamplerGivesAlbedoBitForBit) {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> coord(-12.0, 12.0);
  std::uniform_int_distribution<int> ulps(-8, 8), cell(-200, 200);
  const double scales[] = {0.1, 0.125, 0.05, 0.2, 0.3, 0.5, 1.0, 1e-3, 0.07, 3.7, 100.0};
  const TexturePattern patterns[] = {TexturePattern::plain, TexturePattern::checker, TexturePattern::stripes,
                                     TexturePattern::noise, TexturePattern::bricks};
  auto bits = [](double x) {
    uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  // A coordinate a few ulps from k * scale, where u / scale and u * (1 / scale) may straddle k.
  auto near_edge = [&](double scale) {
    double u = cell(rng) * scale;
    for (int n = ulps(rng); n != 0; n += n > 0 ? -1 : 1) u = std::nextafter(u, n > 0 ? INFINITY : -INFINITY);
    return u;
  };
  long checked = 0;
  for (const double scale : scales) {
    for (const TexturePattern pattern : patterns) {
      const TextureSpec t{pattern, scale, 0.15, 0.85, 7};
      const TextureSampler sampler(t);
      for (int i = 0; i < 20000; ++i) {
        const double u = (i % 2) ? near_edge(scale) : coord(rng);
        const double v = (i % 3) ? near_edge(scale) : coord(rng);
        ASSERT_EQ(bits(sampler(u, v)), bits(albedo(t, u, v)))
            << "pattern " << static_cast<int>(pattern) << " scale " << scale << " at (" << u << ", " << v << ")";
        ++checked;
      }
      for (const double u : {0.0, -0.0, 1e-300, -1e-300, 4.9e-324, -4.9e-324, 3e13, -3e13}) {
        ASSERT_EQ(bits(sampler(u, 0.5 * scale)), bits(albedo(t, u, 0.5 * scale))) << "u " << u;
        ASSERT_EQ(bits(sampler(0.5 * scale, u)), bits(albedo(t, 0.5 * scale, u))) << "v " << u;
      }
    }
  }
  EXPECT_EQ(checked, 11L * 5 * 20000);
}

}  // namespace
}  // namespace rig::render
