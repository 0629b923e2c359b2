// The shared public stimuli through the real detector firmware process:
// decoded USART results equal lgmd-replay's, frame by frame.
#include <filesystem>

#include <gtest/gtest.h>

#include "trial_support.hpp"

namespace {

class SharedStimulus : public testing::TestWithParam<const char*> {};

TEST_P(SharedStimulus, OpenLoopEqualsReplayFrameByFrame) {
  const std::filesystem::path dir = LGMD_STIMULI_DIR;
  const std::filesystem::path video = dir / GetParam();
  ASSERT_TRUE(std::filesystem::exists(video))
      << "stimulus " << video << " missing: set the CMake cache variable LGMD_STIMULI_DIR to the "
      << "folder with da.avi, la.avi, dr.avi, lr.avi, dth.avi, grating.avi";
  const auto s = openloop_test::expect_equal_to_replay(
      video.string(), testing::TempDir() + "/openloop_stimuli");
  EXPECT_EQ(s.frames_sent, s.results);
}

// The same with parameters sent over the link (lgmd-openloop --params FILE,
// lgmd-replay --params FILE), a set unlike the compiled-in one.
TEST_P(SharedStimulus, OpenLoopWithParamsEqualsReplayWithParamsFrameByFrame) {
  const std::filesystem::path video = std::filesystem::path(LGMD_STIMULI_DIR) / GetParam();
  ASSERT_TRUE(std::filesystem::exists(video)) << "stimulus " << video << " missing (LGMD_STIMULI_DIR)";
  const auto s = openloop_test::expect_equal_to_replay(video.string(), testing::TempDir() + "/openloop_stimuli",
                                                       std::string(RIG_FIXTURES_DIR) + "/lgmd/link-test.yaml");
  EXPECT_EQ(s.frames_sent, s.results);
}

INSTANTIATE_TEST_SUITE_P(Stimuli, SharedStimulus,
                         testing::Values("da.avi", "la.avi", "dr.avi", "lr.avi", "dth.avi",
                                         "grating.avi"),
                         [](const testing::TestParamInfo<const char*>& p) {
                           return std::filesystem::path(p.param).stem().string();
                         });

}  // namespace
