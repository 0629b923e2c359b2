// Layer tests: hand-worked values on tiny images, and agreement with the
// naive reference (tests/lgmd/reference_model.hpp) on random frames.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lgmd/model.hpp"
#include "reference_model.hpp"

namespace {

using lgmd::BasicModel;
using lgmd::Params;

std::vector<uint8_t> blank(int w, int h, uint8_t v = 0) { return std::vector<uint8_t>(size_t(w) * h, v); }

Params plain() {
  Params p;
  p.selectivity = lgmd::Selectivity::off;
  p.c1 = 0.5f;
  p.c2 = 4.0f;
  return p;
}

// One pixel of a black 7x7 image turns 100 at (3,3). Worked by hand:
// frame 1: P_1 = 100 at the centre, P_0 = 0 so I = 0 and S = P.
//   Ce = S (*) ones(3,3)/9 = 100/9 = 11.111 on the centre's 3x3, so
//   max|Ce| = 11.111, omega = 0.01 + 11.111/4 = 2.78778,
//   G(centre) = 100 * 11.111 / 2.78778 = 398.565 (G * 0.5 >= 15: kept); elsewhere S = 0.
//   K0 = 398.565; the centre of an odd square lies on both diagonals: Left.
//   kappa = 255 tanh((sqrt(398.565/49) - 0.5) / 4) = 255 tanh(0.58800) = 134.757.
// frame 2 (image unchanged): P_2 = 0, I = 100 * w_I: S = -0.3*25 = -7.5 at the
//   four axial neighbours, -0.3*25/sqrt2 = -5.303 at the diagonal ones, so
//   Ce(centre) = -(4*7.5 + 4*5.303)/9 = -5.6904, the largest |Ce|:
//   omega = 0.01 + 5.6904/4 = 1.43259. FFI = sum|P_1| / 49 = 100/49 = 2.0408.
//   No G reaches 30 (largest: S = -7.5 with Ce = -3.56): K0 = 0.
TEST(LgmdLayers, SinglePixelWorkedByHand) {
  BasicModel<16, 16> m;
  ASSERT_TRUE(m.configure(plain(), 7, 7)) << m.error();
  auto img = blank(7, 7);
  EXPECT_NEAR(m.process(img.data(), 7).k0, 0.0f, 1e-6f);
  img[3 * 7 + 3] = 100;
  const lgmd::FrameResult r1 = m.process(img.data(), 7);
  EXPECT_EQ(r1.frame, 1u);
  EXPECT_NEAR(r1.omega, 2.787778f, 1e-4f);
  EXPECT_NEAR(r1.k0, 398.5652f, 2e-3f);
  EXPECT_NEAR(r1.l0, 398.5652f, 2e-3f);
  EXPECT_NEAR(r1.u0 + r1.d0 + r1.r0, 0.0f, 1e-6f);
  EXPECT_NEAR(r1.kappa, 134.757f, 0.01f);
  EXPECT_NEAR(r1.l, r1.kappa, 1e-3f);
  EXPECT_NEAR(r1.ffi, 0.0f, 1e-6f);
  const lgmd::FrameResult r2 = m.process(img.data(), 7);
  EXPECT_NEAR(r2.omega, 1.432589f, 1e-4f);
  EXPECT_NEAR(r2.ffi, 2.040816f, 1e-5f);
  EXPECT_NEAR(r2.k0, 0.0f, 1e-6f);
  EXPECT_NEAR(r2.kappa, 0.0f, 1e-6f);
}

// The same pixel at (3,1) lies in the Up triangle, at (1,3) in Left, (5,3)
// Right, (3,5) Down: the whole K0 goes to that one subfield.
TEST(LgmdLayers, SinglePixelLandsInItsSubfield) {
  struct Case { int x, y; float lgmd::FrameResult::*sub; };
  const Case cases[] = {{3, 1, &lgmd::FrameResult::u0}, {3, 5, &lgmd::FrameResult::d0},
                        {1, 3, &lgmd::FrameResult::l0}, {5, 3, &lgmd::FrameResult::r0}};
  for (const Case& c : cases) {
    BasicModel<16, 16> m;
    ASSERT_TRUE(m.configure(plain(), 7, 7));
    auto img = blank(7, 7);
    m.process(img.data(), 7);
    img[size_t(c.y) * 7 + c.x] = 100;
    const auto r = m.process(img.data(), 7);
    EXPECT_NEAR(r.*c.sub, 398.5652f, 2e-3f) << "pixel " << c.x << "," << c.y;
    EXPECT_NEAR(r.k0, r.*c.sub, 1e-3f);
  }
}

// The grouping threshold: G * C_de >= T_de. A change of 20 on one pixel
// gives G = 20 * 2.222 / (0.01 + 2.222/4) = 79.7 -> kept with T_de = 15 (39.9 >= 15),
// dropped with T_de = 40.
TEST(LgmdLayers, GroupingThresholdDropsWeakCells) {
  for (float t_de : {15.0f, 40.0f}) {
    Params p = plain();
    p.t_de = t_de;
    BasicModel<16, 16> m;
    ASSERT_TRUE(m.configure(p, 7, 7));
    auto img = blank(7, 7);
    m.process(img.data(), 7);
    img[3 * 7 + 3] = 20;
    const auto r = m.process(img.data(), 7);
    const float g = 20.0f * (20.0f / 9.0f) / (0.01f + (20.0f / 9.0f) / 4.0f);
    EXPECT_NEAR(r.k0, t_de < 39.0f ? g : 0.0f, 1e-3f) << "T_de " << t_de;
  }
}

// Random frames of random sizes: the library agrees with the naive reference,
// and the four subfield sums add up to the whole-frame K0 (seed eq. 9).
TEST(LgmdLayers, AgreesWithReferenceAndPartitionsK0) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 6; ++trial) {
    const int w = 5 + int(rng() % 60), h = 5 + int(rng() % 50);
    BasicModel<64, 64> m;
    ASSERT_TRUE(m.configure(plain(), uint16_t(w), uint16_t(h)));
    lgmd_test::ReferenceModel ref(w, h);
    std::vector<uint8_t> img = blank(w, h);
    for (auto& v : img) v = uint8_t(rng() % 256);
    for (int f = 0; f < 6; ++f) {
      // Random blobs of change on a random base: both weak and strong cells.
      for (auto& v : img)
        if (rng() % 4 == 0) v = uint8_t(rng() % 256);
      const auto r = m.process(img.data(), uint32_t(w));
      const auto e = ref.step(img);
      const double tol = 1e-4 * std::max(1.0, e.k0);
      EXPECT_NEAR(r.k0, e.k0, tol) << w << "x" << h << " frame " << f;
      EXPECT_NEAR(double(r.u0) + r.d0 + r.l0 + r.r0, e.k0, tol);
      EXPECT_NEAR(r.u0, e.sub[0], tol);
      EXPECT_NEAR(r.d0, e.sub[1], tol);
      EXPECT_NEAR(r.l0, e.sub[2], tol);
      EXPECT_NEAR(r.r0, e.sub[3], tol);
      EXPECT_NEAR(r.omega, e.omega, 1e-4 * e.omega);
      EXPECT_NEAR(r.ffi, e.ffi, 1e-4 * std::max(1.0, e.ffi));
      EXPECT_NEAR(r.u + r.d + r.l + r.r, r.kappa, 1e-3f * std::max(1.0f, r.kappa));
    }
  }
}

// Zero borders: a change in the corner pixel sees only the in-image part of
// the 3x3 box: Ce = 90/9 = 10 at (0,0), max|Ce| = 10, omega = 2.51,
// G = 90 * 10 / 2.51 = 358.566.
TEST(LgmdLayers, BordersAreZero) {
  BasicModel<16, 16> m;
  ASSERT_TRUE(m.configure(plain(), 6, 5));
  auto img = blank(6, 5);
  m.process(img.data(), 6);
  img[0] = 90;
  const auto r = m.process(img.data(), 6);
  EXPECT_NEAR(r.omega, 2.51f, 1e-4f);
  EXPECT_NEAR(r.k0, 358.5657f, 2e-3f);
  EXPECT_NEAR(r.l0, r.k0, 1e-3f);  // (0,0) of 6x5: centre (0.5, 0.5) is below diagonal 1: Left
}

}  // namespace
