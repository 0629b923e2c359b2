// The shared public stimuli through the real detector firmware, its host
// build as a process and its board image in the STM32F407 emulator: decoded
// USART results equal lgmd-replay's, frame by frame (so the two builds equal
// each other: both are compiled with -ffp-contract=off).
#include <cstdlib>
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

// The board image (CTest openloop_board_stimuli, labels board and stimuli;
// RIG_BOARD_IMAGES_DIR as for the other board tests).
std::string detector_image() {
  const char* env = std::getenv("RIG_BOARD_IMAGES_DIR");
  return std::string(env != nullptr && *env != '\0' ? env : RIG_BOARD_IMAGES_DIR_DEFAULT) + "/lgmd-detector.elf";
}

// The C-LGMD's budget on the M4: one 30 fps frame period at 168 MHz
// (docs/board_endpoint.md, "Cycles per frame").
constexpr uint32_t kFrameBudgetCycles = 5'600'000;

TEST_P(SharedStimulus, BoardImageEqualsReplayFrameByFrame) {
  const std::filesystem::path video = std::filesystem::path(LGMD_STIMULI_DIR) / GetParam();
  ASSERT_TRUE(std::filesystem::exists(video)) << "stimulus " << video << " missing (LGMD_STIMULI_DIR)";
  const std::string elf = detector_image();
  ASSERT_TRUE(std::filesystem::exists(elf)) << elf << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const auto s = openloop_test::expect_equal_to_replay(video.string(), testing::TempDir() + "/openloop_stimuli", "", elf);
  EXPECT_EQ(s.frames_sent, s.results);
  EXPECT_EQ(s.firmware_kind, "board");
  EXPECT_EQ(s.board_image_sha256.size(), 64u);
  ASSERT_TRUE(s.compute_cycles.read) << s.compute_cycles.why_not;
  EXPECT_EQ(s.compute_cycles.frames_processed, s.results);
  EXPECT_GT(s.compute_cycles.mean(), 100'000.0);  // the model ran on every frame
  EXPECT_LE(s.compute_cycles.max, kFrameBudgetCycles);
}

TEST_P(SharedStimulus, BoardImageWithParamsEqualsReplayWithParamsFrameByFrame) {
  const std::filesystem::path video = std::filesystem::path(LGMD_STIMULI_DIR) / GetParam();
  ASSERT_TRUE(std::filesystem::exists(video)) << "stimulus " << video << " missing (LGMD_STIMULI_DIR)";
  const std::string elf = detector_image();
  ASSERT_TRUE(std::filesystem::exists(elf)) << elf << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const auto s = openloop_test::expect_equal_to_replay(video.string(), testing::TempDir() + "/openloop_stimuli",
                                                       std::string(RIG_FIXTURES_DIR) + "/lgmd/link-test.yaml", elf);
  EXPECT_EQ(s.frames_sent, s.results);
}

INSTANTIATE_TEST_SUITE_P(Stimuli, SharedStimulus,
                         testing::Values("da.avi", "la.avi", "dr.avi", "lr.avi", "dth.avi",
                                         "grating.avi"),
                         [](const testing::TestParamInfo<const char*>& p) {
                           return std::filesystem::path(p.param).stem().string();
                         });

}  // namespace
