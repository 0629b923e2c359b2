// Directional stimuli from lgmd-stimgen through the real detector firmware
// process: the decoded USART results equal lgmd-replay's, frame by frame.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "tools/stimgen/stimulus.hpp"
#include "trial_support.hpp"

namespace {

namespace fs = std::filesystem;

std::string make_stimulus(tools::stimgen::Where where, const std::string& name, int frames = 40,
                          uint32_t seed = 7) {
  tools::stimgen::StimulusSpec spec;
  spec.kind = tools::stimgen::Kind::approach;
  spec.where = where;
  spec.texture = tools::stimgen::Texture::blobs;
  spec.noise_sigma = 2.0;
  spec.frames = frames;
  spec.seed = seed;
  const std::string dir = testing::TempDir() + "/openloop_trial";
  fs::create_directories(dir);
  const std::string path = dir + "/" + name + ".avi";
  std::string error;
  EXPECT_TRUE(tools::stimgen::write_video(spec, path, error)) << error;
  return path;
}

class Directional : public testing::TestWithParam<tools::stimgen::Where> {};

TEST_P(Directional, OpenLoopEqualsReplayFrameByFrame) {
  const std::string name = std::string("approach_") + tools::stimgen::to_string(GetParam());
  const auto s = openloop_test::expect_equal_to_replay(make_stimulus(GetParam(), name),
                                                       testing::TempDir() + "/openloop_trial");
  EXPECT_EQ(s.frames_sent, 55u);  // lead-in 10 + 40 + hold 5
  // Not a vacuous equality: the approach excites the model.
  float peak = 0.0f;
  for (const auto& r : s.decoded) peak = std::max(peak, r.kappa);
  EXPECT_GT(peak, 0.0f) << name << ": the stimulus never excited the model";
}

INSTANTIATE_TEST_SUITE_P(Approach, Directional,
                         testing::Values(tools::stimgen::Where::up, tools::stimgen::Where::down,
                                         tools::stimgen::Where::left, tools::stimgen::Where::right),
                         [](const testing::TestParamInfo<tools::stimgen::Where>& p) {
                           return std::string(tools::stimgen::to_string(p.param));
                         });

}  // namespace
