// Height from ranger + vertical acceleration, with an accelerometer bias.
#include "fc/estimation/height_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(HeightFilter, TracksAClimbAndLearnsTheAccelBias) {
  fc::estimation::HeightFilter f({3.0f, 3.0f, 0.5f});
  f.reset(0.5f);
  const float bias = 0.15f;  // m/s^2 on the vertical accelerometer
  double h = 0.5, v = 0.0;
  for (int i = 0; i < 30 * 500; ++i) {
    const double t = i * 0.002;
    const double a = (t > 5.0 && t < 6.0) ? 0.5 : ((t >= 6.0 && t < 7.0) ? -0.5 : 0.0);
    v += a * 0.002;
    h += v * 0.002;
    f.predict(static_cast<float>(a) + bias, 0.002f);
    if (i % 35 == 0) f.correct(static_cast<float>(std::round(h * 100.0) / 100.0), 0.07f);  // SRF02: 1 cm, 14 Hz
  }
  EXPECT_NEAR(f.height_m(), h, 0.01);
  EXPECT_NEAR(f.climb_rate_mps(), 0.0f, 0.02f);
  EXPECT_NEAR(f.accel_bias_mps2(), bias, 0.03f);
}

TEST(HeightFilter, CoastsOnTheAccelerometerWithoutRanger) {
  fc::estimation::HeightFilter f({3.0f, 3.0f, 0.5f});
  f.reset(1.0f);
  for (int i = 0; i < 500; ++i) f.predict(0.0f, 0.002f);
  EXPECT_NEAR(f.height_m(), 1.0f, 1e-5f);
  for (int i = 0; i < 500; ++i) f.predict(1.0f, 0.002f);  // 1 s at 1 m/s^2
  EXPECT_NEAR(f.climb_rate_mps(), 1.0f, 1e-3f);
  EXPECT_NEAR(f.height_m(), 1.5f, 1e-2f);
}

}  // namespace
