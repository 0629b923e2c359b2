// lgmd::portable::tanh and exp (the model's normalisation, the same bits on
// board and host): against the host library in long double, within one float
// ulp two-sided, with the points that take each branch, and the edges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "lgmd/portable_math.hpp"

namespace {

// Distance in float ulps between a float and an exact value.
double ulps_off(float got, long double exact) {
  const float nearest = static_cast<float>(exact);
  const float next = std::nextafter(nearest, std::numeric_limits<float>::infinity());
  const long double ulp = static_cast<long double>(next) - static_cast<long double>(nearest);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

TEST(PortableMath, TanhIsWithinHalfAnUlpOrSoOfTheTrueValue) {
  int checked = 0;
  double worst = 0.0;
  for (float x = 1e-6f; x < 12.0f; x *= 1.0137f) {
    for (const float v : {x, -x}) {
      const double off = ulps_off(lgmd::portable::tanh(v), std::tanh(static_cast<long double>(v)));
      worst = off > worst ? off : worst;
      ++checked;
    }
  }
  EXPECT_GT(checked, 2000);
  // Correctly rounded would be 0.5; the double path may miss an edge by 1e-16.
  EXPECT_LE(worst, 0.5 + 1e-6) << "worst " << worst << " ulp";
  EXPECT_GT(worst, 0.0);  // the check can see a difference at all
}

TEST(PortableMath, TanhBranchesAndEdges) {
  EXPECT_EQ(lgmd::portable::tanh(0.0f), 0.0f);
  EXPECT_EQ(lgmd::portable::tanh(20.0f), 1.0f);
  EXPECT_EQ(lgmd::portable::tanh(-20.0f), -1.0f);
  EXPECT_EQ(lgmd::portable::tanh(1e-30f), 1e-30f);
  // Either side of the series/exp boundary at 0.01 agree with the true value.
  for (const float x : {0.0099999f, 0.01f, 0.0100001f, 9.99f, 10.0f, 10.01f})
    EXPECT_LE(ulps_off(lgmd::portable::tanh(x), std::tanh(static_cast<long double>(x))), 0.5 + 1e-6) << x;
  // The value the model's worked example uses (test_layers.cpp).
  EXPECT_NEAR(255.0f * lgmd::portable::tanh(0.58800f), 134.757f, 0.01f);
}

TEST(PortableMath, ExpIsWithinHalfAnUlpOrSoOfTheTrueValue) {
  double worst = 0.0;
  int checked = 0;
  for (float y = -87.0f; y < 88.0f; y += 0.0731f) {
    const double off = ulps_off(lgmd::portable::exp(y), std::exp(static_cast<long double>(y)));
    worst = off > worst ? off : worst;
    ++checked;
  }
  EXPECT_GT(checked, 2000);
  EXPECT_LE(worst, 0.5 + 1e-6) << "worst " << worst << " ulp";
  EXPECT_EQ(lgmd::portable::exp(0.0f), 1.0f);
  EXPECT_EQ(lgmd::portable::exp(100.0f), HUGE_VALF);
  EXPECT_EQ(lgmd::portable::exp(-200.0f), 0.0f);
}

}  // namespace
