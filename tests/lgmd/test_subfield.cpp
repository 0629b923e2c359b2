// The diagonal partition (seed eq. 4-9) and its stated tie rule.
#include <gtest/gtest.h>

#include "lgmd/model.hpp"
#include "lgmd/subfield.hpp"

namespace {

using lgmd::Subfield;
using lgmd::subfield_of;

TEST(LgmdSubfield, CornersAndEdgeMiddles) {
  EXPECT_EQ(subfield_of(49, 0, 99, 72), Subfield::up);
  EXPECT_EQ(subfield_of(49, 71, 99, 72), Subfield::down);
  EXPECT_EQ(subfield_of(0, 36, 99, 72), Subfield::left);
  EXPECT_EQ(subfield_of(98, 36, 99, 72), Subfield::right);
}

// On a square image the diagonals run through pixel centres: those pixels go
// to Left or Right, and the exact centre (odd size) to Left.
TEST(LgmdSubfield, TieRuleOnTheDiagonals) {
  for (uint32_t i = 0; i < 7; ++i) {
    const Subfield s = subfield_of(i, i, 7, 7);  // diagonal 1
    EXPECT_TRUE(s == Subfield::left || s == Subfield::right) << i;
    EXPECT_EQ(s, i <= 3 ? Subfield::left : Subfield::right) << i;
    const Subfield t = subfield_of(6 - i, i, 7, 7);  // diagonal 2
    EXPECT_EQ(t, 6 - i <= 3 ? Subfield::left : Subfield::right) << i;
  }
  EXPECT_EQ(subfield_of(3, 3, 7, 7), Subfield::left);
}

// Every size: each pixel in exactly one subfield (by construction) and the
// four are mirror images: Left/Right swap under x -> w-1-x, Up/Down under y.
TEST(LgmdSubfield, PartitionIsMirrorSymmetricExceptTies) {
  for (uint32_t w = 1; w <= 40; ++w)
    for (uint32_t h = 1; h <= 30; ++h) {
      uint32_t count[4] = {0, 0, 0, 0};
      for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
          const Subfield s = subfield_of(x, y, w, h);
          ++count[static_cast<int>(s)];
          if (s == Subfield::up) {
            EXPECT_EQ(subfield_of(x, h - 1 - y, w, h), Subfield::down);
          }
          if (s == Subfield::left && 2 * x + 1 != w) {
            EXPECT_EQ(subfield_of(w - 1 - x, y, w, h), Subfield::right) << w << "x" << h;
          }
        }
      EXPECT_EQ(count[0] + count[1] + count[2] + count[3], w * h);
      EXPECT_EQ(count[0], count[1]) << w << "x" << h;
    }
}

// At the board size each triangle holds 20-30 % of the 99*72 = 7128 cells.
TEST(LgmdSubfield, BoardSizeShares) {
  uint32_t count[4] = {0, 0, 0, 0};
  for (uint32_t y = 0; y < 72; ++y)
    for (uint32_t x = 0; x < 99; ++x) ++count[static_cast<int>(subfield_of(x, y, 99, 72))];
  for (uint32_t c : count) {
    EXPECT_GT(c, 7128u / 5);
    EXPECT_LT(c, 7128u * 3 / 10);
  }
  EXPECT_EQ(count[0], count[1]);
  // 99 is odd: the centre column's pixels between the diagonals go to Left.
  EXPECT_GE(count[2], count[3]);
  EXPECT_LE(count[2] - count[3], 72u);
}

}  // namespace
