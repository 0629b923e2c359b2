// Directional stimuli from lgmd-stimgen through the real detector firmware
// process: the decoded USART results equal lgmd-replay's, frame by frame.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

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

// Parameters sent over the link reach the model: lgmd-openloop --params
// equals lgmd-replay --params, and differs from the compiled-in set's run.
TEST(DirectionalParams, OpenLoopWithParamsEqualsReplayWithParams) {
  const std::string video = make_stimulus(tools::stimgen::Where::left, "approach_left_params");
  const auto with = openloop_test::expect_equal_to_replay(video, testing::TempDir() + "/openloop_trial",
                                                          std::string(RIG_FIXTURES_DIR) + "/lgmd/link-test.yaml");
  const auto without = openloop_test::expect_equal_to_replay(video, testing::TempDir() + "/openloop_trial");
  ASSERT_EQ(with.decoded.size(), without.decoded.size());
  bool differ = false;
  for (size_t k = 0; k < with.decoded.size(); ++k)
    differ = differ || with.decoded[k].kappa != without.decoded[k].kappa || with.decoded[k].spike != without.decoded[k].spike;
  EXPECT_TRUE(differ) << "the sent parameters changed nothing: were they applied?";
}

TEST(DirectionalParams, AParameterFileOutOfRangeIsRefusedNamingItsLine) {
  const std::string video = make_stimulus(tools::stimgen::Where::left, "approach_left_badparams", 10);
  const std::string bad = testing::TempDir() + "/openloop_trial/bad-params.yaml";
  std::ofstream(bad) << "t_s: 45\nrise_window: 40\n";
  tools::openloop::OpenloopOptions o = openloop_test::trial_options(video, testing::TempDir() + "/openloop_trial/bad.csv");
  o.params_path = bad;
  std::ostringstream out, err;
  EXPECT_EQ(tools::openloop::run_openloop(o, out, err), 1);
  EXPECT_NE(err.str().find(bad + ":2: key 'rise_window'"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(testing::TempDir() + "/openloop_trial/bad.csv"));
}

INSTANTIATE_TEST_SUITE_P(Approach, Directional,
                         testing::Values(tools::stimgen::Where::up, tools::stimgen::Where::down,
                                         tools::stimgen::Where::left, tools::stimgen::Where::right),
                         [](const testing::TestParamInfo<tools::stimgen::Where>& p) {
                           return std::string(tools::stimgen::to_string(p.param));
                         });

}  // namespace
