// Camera image faults: each changes exactly the frames it should, is
// counted, and one that never struck is named; drops and noise are seeded.
#include "rig/trial/camera_fault_injector.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using rig::trial::CameraFaultInjector;

cv::Mat scene(int frame) {
  cv::Mat m(12, 16, CV_8UC1, cv::Scalar(100));
  m.at<uint8_t>(0, frame % 16) = 200;  // a different image every frame
  return m;
}

uint64_t counter(const CameraFaultInjector& inj, const std::string& name) {
  for (const auto& [k, v] : inj.counters())
    if (k == name) return v;
  ADD_FAILURE() << "no counter " << name;
  return 0;
}

constexpr uint64_t kPeriodUs = 33333;

TEST(CameraFaults, NoneConfiguredLeavesEveryFrameAlone) {
  CameraFaultInjector inj({}, 1);
  for (int k = 0; k < 30; ++k) {
    cv::Mat m = scene(k);
    ASSERT_TRUE(inj.apply(static_cast<uint64_t>(k) * kPeriodUs, m));
    EXPECT_EQ(cv::norm(m, scene(k), cv::NORM_INF), 0.0);
  }
  EXPECT_TRUE(inj.counters().empty());
}

TEST(CameraFaults, FrozenBlackoutAndGainInTheirWindows) {
  rig::scenario::CameraFaults f;
  f.frozen_windows_s = {{0.2, 0.3}};     // frames 7..9 (frame 6 is at 0.199998 s)
  f.blackout_windows_s = {{0.5, 0.6}};   // frames 16..18
  f.gain_steps = {{0.8, 2.0}};           // frames 25..29
  CameraFaultInjector inj(f, 1);
  cv::Mat last_out;  // what the previous frame delivered
  for (int k = 0; k < 30; ++k) {
    const double t = static_cast<double>(k) * kPeriodUs / 1e6;
    cv::Mat m = scene(k);
    ASSERT_TRUE(inj.apply(static_cast<uint64_t>(k) * kPeriodUs, m));
    if (t >= 0.2 && t < 0.3) {
      EXPECT_EQ(cv::norm(m, last_out, cv::NORM_INF), 0.0) << k;
    } else if (t >= 0.5 && t < 0.6) {
      EXPECT_EQ(cv::countNonZero(m), 0) << k;
    } else if (t >= 0.8) {
      EXPECT_EQ(m.at<uint8_t>(5, 5), 200) << k;
      EXPECT_EQ(m.at<uint8_t>(0, k % 16), 255) << k;  // saturates
    } else {
      EXPECT_EQ(cv::norm(m, scene(k), cv::NORM_INF), 0.0) << k;
    }
    last_out = m.clone();
  }
  EXPECT_EQ(counter(inj, "camera_frames_frozen"), 3u);
  EXPECT_EQ(counter(inj, "camera_frames_blacked_out"), 3u);
  EXPECT_EQ(counter(inj, "camera_frames_gain_changed"), 5u);
  EXPECT_TRUE(inj.not_applied().empty());
}

TEST(CameraFaults, DropsAndNoiseAreSeeded) {
  rig::scenario::CameraFaults f;
  f.drop_rate = 0.25;
  f.noise_sd = 10.0;
  auto run = [&](uint64_t seed, std::vector<int>& dropped, double& sum) {
    CameraFaultInjector inj(f, seed);
    sum = 0;
    for (int k = 0; k < 400; ++k) {
      cv::Mat m = scene(k);
      if (!inj.apply(static_cast<uint64_t>(k) * kPeriodUs, m)) {
        dropped.push_back(k);
        continue;
      }
      sum += cv::sum(m)[0];
      EXPECT_GT(cv::norm(m, scene(k), cv::NORM_INF), 0.0) << k;  // noise changed it
    }
    EXPECT_EQ(counter(inj, "camera_frames_dropped"), dropped.size());
    EXPECT_EQ(counter(inj, "camera_frames_noisy"), 400u - dropped.size());
  };
  std::vector<int> a, b, c;
  double sa = 0, sb = 0, sc = 0;
  run(3, a, sa);
  run(3, b, sb);
  run(4, c, sc);
  EXPECT_EQ(a, b);
  EXPECT_EQ(sa, sb);
  EXPECT_NE(a, c);
  EXPECT_GT(a.size(), 70u);
  EXPECT_LT(a.size(), 130u);
}

TEST(CameraFaults, VsyncOffsetsAreBoundedSeededAndKeepTheOrder) {
  rig::scenario::CameraFaults f;
  f.vsync_jitter_us = 5000;
  const CameraFaultInjector a(f, 3), again(f, 3), other(f, 4);
  int64_t lo = 0, hi = 0, sum = 0;
  uint64_t differ = 0;
  int64_t previous_vsync = 0;
  constexpr int kFrames = 2000;
  for (int k = 0; k < kFrames; ++k) {
    const int64_t d = a.vsync_offset_us(static_cast<uint64_t>(k));
    EXPECT_GE(d, -5000);
    EXPECT_LE(d, 5000);
    EXPECT_EQ(d, a.vsync_offset_us(static_cast<uint64_t>(k))) << "asking twice gives the same";
    EXPECT_EQ(d, again.vsync_offset_us(static_cast<uint64_t>(k))) << "same seed, same offsets";
    differ += d != other.vsync_offset_us(static_cast<uint64_t>(k));
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    sum += d;
    const int64_t vsync = (k + 1) * static_cast<int64_t>(kPeriodUs) + d;
    EXPECT_GT(vsync, previous_vsync) << "frame " << k << " before its predecessor";
    previous_vsync = vsync;
  }
  EXPECT_GT(differ, kFrames * 9 / 10u) << "another seed, other offsets";
  // Uniform over [-5000, 5000]: the extremes come close to the bounds and the
  // mean is near 0 (sd of the mean 2887 / sqrt(2000) = 65 us).
  EXPECT_LT(lo, -4900);
  EXPECT_GT(hi, 4900);
  EXPECT_NEAR(static_cast<double>(sum) / kFrames, 0.0, 5 * 65.0);

  const CameraFaultInjector none({}, 3);
  EXPECT_EQ(none.vsync_offset_us(7), 0);
}

TEST(CameraFaults, JitteredFramesAreCountedAndAJitterThatNeverStruckIsNamed) {
  rig::scenario::CameraFaults f;
  f.vsync_jitter_us = 100;
  CameraFaultInjector inj(f, 9);
  EXPECT_EQ(inj.not_applied(), (std::vector<std::string>{"camera.faults.vsync_jitter_us"}));
  uint64_t moved = 0;
  for (int k = 0; k < 50; ++k) {
    cv::Mat m = scene(k);
    const int64_t d = inj.vsync_offset_us(static_cast<uint64_t>(k));
    moved += d != 0;
    ASSERT_TRUE(inj.apply(static_cast<uint64_t>(k + 1) * kPeriodUs + static_cast<uint64_t>(d), m, d));
    EXPECT_EQ(cv::norm(m, scene(k), cv::NORM_INF), 0.0) << "the image is not changed";
  }
  EXPECT_GT(moved, 40u);
  EXPECT_EQ(counter(inj, "camera_frames_jittered"), moved);
  EXPECT_TRUE(inj.not_applied().empty());
}

TEST(CameraFaults, AWindowAfterTheEndIsNamed) {
  rig::scenario::CameraFaults f;
  f.blackout_windows_s = {{100, 200}};
  f.gain_steps = {{0.0, 0.5}};
  CameraFaultInjector inj(f, 1);
  for (int k = 0; k < 10; ++k) {
    cv::Mat m = scene(k);
    inj.apply(static_cast<uint64_t>(k) * kPeriodUs, m);
  }
  EXPECT_EQ(inj.not_applied(), (std::vector<std::string>{"camera.faults.blackout_windows"}));
}

}  // namespace
