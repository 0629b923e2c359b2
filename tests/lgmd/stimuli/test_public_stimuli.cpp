// The six public stimuli (LGMD_STIMULI_DIR, outside the repository): a
// collision for the approaching squares (da, la) during the approach, and
// none for receding (dr, lr), translating (dth) and whole-field (grating).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>

#include "lgmd/model.hpp"
#include "tools/replay/video_source.hpp"

namespace {

struct Replay {
  int frames = 0;
  int first_collision = -1;
  int first_motion = -1;  // first frame with any luminance change
  int last_motion = -1;
  float max_kappa = 0;
};

Replay replay(const std::string& name) {
  const std::string path = std::string(LGMD_STIMULI_DIR) + "/" + name;
  Replay out;
  if (!std::filesystem::is_directory(LGMD_STIMULI_DIR)) {
    ADD_FAILURE() << "LGMD_STIMULI_DIR '" << LGMD_STIMULI_DIR
                  << "' does not exist: set -DLGMD_STIMULI_DIR=<folder with da.avi, la.avi, ...>";
    return out;
  }
  tools::replay::VideoSource video;
  std::string error;
  if (!video.open(path, lgmd::kDefaultWidth, lgmd::kDefaultHeight, error)) {
    ADD_FAILURE() << error;
    return out;
  }
  static lgmd::Model model;
  EXPECT_TRUE(model.configure(lgmd::Params{}, lgmd::kDefaultWidth, lgmd::kDefaultHeight));
  cv::Mat lum, prev;
  while (video.next(lum)) {
    const lgmd::FrameResult& r = model.process(lum.ptr<uint8_t>(0), uint32_t(lum.step[0]));
    if (!prev.empty() && cv::norm(lum, prev, cv::NORM_INF) > 0) {
      if (out.first_motion < 0) out.first_motion = out.frames;
      out.last_motion = out.frames;
    }
    lum.copyTo(prev);
    out.max_kappa = std::max(out.max_kappa, r.kappa);
    if (r.collision && out.first_collision < 0) out.first_collision = out.frames;
    ++out.frames;
  }
  std::cout << "[stimuli] " << name << ": " << out.frames << " frames, motion " << out.first_motion << ".."
            << out.last_motion << ", max kappa " << out.max_kappa << ", first collision " << out.first_collision
            << "\n";
  EXPECT_GT(out.frames, 0) << path;
  return out;
}

TEST(LgmdPublicStimuli, ApproachingSquaresCollideDuringTheApproach) {
  for (const char* name : {"da.avi", "la.avi"}) {
    const Replay r = replay(name);
    ASSERT_GE(r.first_collision, 0) << name;
    EXPECT_GT(r.first_collision, r.first_motion) << name << ": collision in the still lead-in";
    EXPECT_LE(r.first_collision, r.last_motion) << name << ": collision after the approach ended";
  }
}

TEST(LgmdPublicStimuli, RecedingTranslatingAndGratingDoNot) {
  for (const char* name : {"dr.avi", "lr.avi", "dth.avi", "grating.avi"}) {
    const Replay r = replay(name);
    EXPECT_LT(r.first_collision, 0) << name << ": collision at frame " << r.first_collision;
  }
}

}  // namespace
