#include "rig/render/texture.hpp"

#include <cmath>
#include <cstdint>

namespace rig::render {
namespace {

// A lattice cell's hash: one multiply per coordinate, then a 32-bit
// xorshift-multiply finaliser (the second half of MurmurHash3's fmix32).
// Deterministic value noise without any generator state.
uint32_t hash_cell(int64_t x, int64_t y, uint32_t seed) {
  uint32_t h = static_cast<uint32_t>(x) * 0x8DA6B343u ^ static_cast<uint32_t>(y) * 0xD8163841u ^ seed * 0xCB1AB31Fu;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  return h;
}

double cell_value(int64_t x, int64_t y, uint32_t seed) { return (hash_cell(x, y, seed) >> 8) * (1.0 / 16777216.0); }

// floor() as an integer without a libm call (this is the renderer's inner loop).
int64_t floor_int(double x) {
  const auto i = static_cast<int64_t>(x);
  return x < static_cast<double>(i) ? i - 1 : i;
}

double smooth(double t) { return t * t * (3.0 - 2.0 * t); }

double value_noise(double a, double b, uint32_t seed) {
  const int64_t ia = floor_int(a), ib = floor_int(b);
  const double sa = smooth(a - static_cast<double>(ia)), sb = smooth(b - static_cast<double>(ib));
  const double v00 = cell_value(ia, ib, seed), v10 = cell_value(ia + 1, ib, seed);
  const double v01 = cell_value(ia, ib + 1, seed), v11 = cell_value(ia + 1, ib + 1, seed);
  return (v00 + (v10 - v00) * sa) + ((v01 + (v11 - v01) * sa) - (v00 + (v10 - v00) * sa)) * sb;
}

bool odd(double x) { return (floor_int(x) & 1) != 0; }

}  // namespace

double albedo(const world::TextureSpec& t, double u_m, double v_m) {
  const double a = u_m / t.scale_m, b = v_m / t.scale_m;
  using world::TexturePattern;
  switch (t.pattern) {
    case TexturePattern::plain: return t.light_albedo;
    case TexturePattern::checker: return odd(a) != odd(b) ? t.dark_albedo : t.light_albedo;
    case TexturePattern::stripes: return odd(a) ? t.dark_albedo : t.light_albedo;
    case TexturePattern::noise: return t.dark_albedo + (t.light_albedo - t.dark_albedo) * value_noise(a, b, t.seed);
    case TexturePattern::bricks: {
      // Bricks 2 x 1 scale units, every other row shifted by half a brick; mortar is the dark part.
      const int64_t row = floor_int(b);
      const double along = a / 2.0 + ((row & 1) ? 0.5 : 0.0);
      const bool mortar = (b - static_cast<double>(row)) < 0.12 || (along - static_cast<double>(floor_int(along))) < 0.06;
      return mortar ? t.dark_albedo : t.light_albedo;
    }
  }
  return t.light_albedo;
}

}  // namespace rig::render
