#pragma once
// The four competitive subfields (seed eq. 4-9, Fig. "Image dividing method").
//
// The two image diagonals split the frame into triangles Up (top), Down
// (bottom), Left and Right. Pixel (x, y) (x = column, y = row, origin top left)
// is judged by its centre (x + 0.5, y + 0.5) against the diagonals from
// (0, 0) to (w, h) and from (w, 0) to (0, h), in exact integer arithmetic.
// Tie rule: a pixel whose centre lies on a diagonal belongs to the horizontal
// triangle (Left or Right); the one pixel that may lie on both (the exact
// centre, odd w and h) belongs to Left. So every pixel belongs to exactly one
// subfield and U0 + D0 + L0 + R0 = K0.
#include <cstdint>

namespace lgmd {

enum class Subfield : uint8_t { up = 0, down = 1, left = 2, right = 3 };

constexpr const char* to_string(Subfield s) {
  switch (s) {
    case Subfield::up: return "up";
    case Subfield::down: return "down";
    case Subfield::left: return "left";
    case Subfield::right: return "right";
  }
  return "up";
}

constexpr Subfield subfield_of(uint32_t x, uint32_t y, uint32_t w, uint32_t h) {
  // a > 0: centre below diagonal 1 (y > x*h/w); b > 0: below diagonal 2.
  const int64_t cx = int64_t{2} * x + 1;  // 2 * centre x
  const int64_t cy = int64_t{2} * y + 1;
  const int64_t a = cy * w - cx * h;
  const int64_t b = cy * w + cx * h - int64_t{2} * w * h;
  if (a < 0 && b < 0) return Subfield::up;
  if (a > 0 && b > 0) return Subfield::down;
  return cx <= int64_t{w} ? Subfield::left : Subfield::right;
}

}  // namespace lgmd
