// The fault tally every injector reports through, and the window test they
// share: a window opens at exactly the quantum its edge names.
#include "rig/trial/fault_tally.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using rig::trial::FaultTally;

TEST(FaultTally, CountsOnlyConfiguredFaultsAndNamesThoseThatNeverStruck) {
  FaultTally t("camera.faults.", {{"drop_rate", "camera_frames_dropped", true},
                                  {"noise_sd", "camera_frames_noisy", false},
                                  {"gain_steps", "camera_frames_gain_changed", true}});
  t.strike(0);
  t.strike(0, 2);
  const auto counters = t.counters();
  ASSERT_EQ(counters.size(), 2u);
  EXPECT_EQ(counters[0].first, "camera_frames_dropped");
  EXPECT_EQ(counters[0].second, 3u);
  EXPECT_EQ(counters[1].first, "camera_frames_gain_changed");
  EXPECT_EQ(counters[1].second, 0u);
  EXPECT_EQ(t.not_applied(), std::vector<std::string>{"camera.faults.gain_steps"});
  EXPECT_TRUE(t.configured(2));
  EXPECT_FALSE(t.configured(1));
  EXPECT_EQ(t.count(0), 3u);
}

TEST(FaultTally, EveryCentisecondEdgeOpensAtItsOwnMicrosecond) {
  // The scenario's edges are decimal seconds parsed to doubles; the quantum
  // that starts on the edge must be inside, the one before it outside.
  for (int cs = 1; cs <= 20000; ++cs) {
    const double edge_s = std::stod(std::to_string(cs / 100) + "." + std::to_string(100 + cs % 100).substr(1));
    const rig::scenario::Windows w = {{edge_s, edge_s + 1.0}};
    const uint64_t edge_us = static_cast<uint64_t>(cs) * 10'000;
    ASSERT_TRUE(rig::trial::in_windows(w, rig::trial::window_seconds(edge_us))) << edge_s << " s";
    ASSERT_FALSE(rig::trial::in_windows(w, rig::trial::window_seconds(edge_us - 1))) << edge_s << " s";
  }
}

TEST(FaultTally, WindowsAreHalfOpen) {
  const rig::scenario::Windows w = {{0.07, 0.09}, {1.0, 1.5}};
  EXPECT_FALSE(rig::trial::in_windows(w, 0.069999));
  EXPECT_TRUE(rig::trial::in_windows(w, 0.07));
  EXPECT_FALSE(rig::trial::in_windows(w, 0.09));
  EXPECT_TRUE(rig::trial::in_windows(w, 1.2));
  EXPECT_FALSE(rig::trial::in_windows({}, 0.0));
}

}  // namespace
