#pragma once
// Surface patterns: albedo as a pure function of the surface coordinates, so
// the same point always has the same grey (no state, no random generator).
#include <cmath>
#include <cstdint>

#include "rig/world/world_spec.hpp"

namespace rig::render {

// Albedo in [0, 1] at surface coordinates (u_m, v_m), metres along the
// surface's two axes, from one of its corners.
double albedo(const world::TextureSpec& texture, double u_m, double v_m);

// albedo() for many look-ups on one surface, bit for bit the same value:
// the renderer's inner loop. albedo() divides the coordinates by scale_m;
// checker and stripes need only the parity of floor(u_m / scale_m), which
// u_m * (1 / scale_m) gives as well unless it lies within a few ulps of an
// integer (the two differ by at most 3 ulps), so those patterns multiply and
// divide only near a cell edge. Plain surfaces need no coordinates at all.
class TextureSampler {
 public:
  TextureSampler() : TextureSampler(world::TextureSpec{}) {}
  explicit TextureSampler(const world::TextureSpec& texture)
      : texture_(texture), inv_scale_(1.0 / texture.scale_m) {}

  const world::TextureSpec& spec() const { return texture_; }

  // True when the value does not depend on the coordinates (the caller may
  // then skip computing them).
  bool constant() const { return texture_.pattern == world::TexturePattern::plain; }

  double operator()(double u_m, double v_m) const {
    using world::TexturePattern;
    bool odd_a = false, odd_b = false;
    switch (texture_.pattern) {
      case TexturePattern::plain: return texture_.light_albedo;
      case TexturePattern::checker:
        if (cell_is_odd(u_m * inv_scale_, odd_a) && cell_is_odd(v_m * inv_scale_, odd_b)) {
          return odd_a != odd_b ? texture_.dark_albedo : texture_.light_albedo;
        }
        break;
      case TexturePattern::stripes:
        if (cell_is_odd(u_m * inv_scale_, odd_a)) return odd_a ? texture_.dark_albedo : texture_.light_albedo;
        break;
      default: break;
    }
    return albedo(texture_, u_m, v_m);
  }

 private:
  // Parity of floor(q), q = u_m / scale_m rounded (what albedo() uses),
  // from x = u_m * inv_scale_; false (undecided) when x is so close to an
  // integer that q could lie on the other side of it. q and x come from
  // three roundings in all, so they differ by under 2 ulps of x (no
  // underflow matters: |x| < 2^-40 is always undecided); the margin
  // (|x| + 1) 2^-40 is thousands of times that. |x| < 2^52 keeps the
  // integer part and x - floor(x) exact.
  static bool cell_is_odd(double x, bool& odd) {
    const double ax = std::abs(x);
    if (!(ax < 0x1p52)) return false;  // also NaN
    const auto i = static_cast<int64_t>(x);
    const int64_t k = x < static_cast<double>(i) ? i - 1 : i;
    const double frac = x - static_cast<double>(k);
    const double margin = (ax + 1.0) * 0x1p-40;
    if (frac <= margin || frac >= 1.0 - margin) return false;
    odd = (k & 1) != 0;
    return true;
  }

  world::TextureSpec texture_;
  double inv_scale_;
};

}  // namespace rig::render
