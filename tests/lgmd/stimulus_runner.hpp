#pragma once
// Runs a stimgen stimulus through the board-size model the way lgmd-replay
// does (render at the stimulus size, INTER_AREA down to 99x72).
#include <vector>

#include <opencv2/imgproc.hpp>

#include "lgmd/model.hpp"
#include "tools/stimgen/stimulus.hpp"

namespace lgmd_test {

struct Run {
  std::vector<lgmd::FrameResult> frames;
  int first_collision = -1;
  float max_kappa = 0.0f;
};

inline Run run_stimulus(const tools::stimgen::StimulusSpec& spec, const lgmd::Params& params = lgmd::Params{},
                        int w = lgmd::kDefaultWidth, int h = lgmd::kDefaultHeight) {
  static lgmd::Model model;  // 39 KB: kept off the stack; reconfigured per run
  Run run;
  if (!model.configure(params, uint16_t(w), uint16_t(h))) return run;
  tools::stimgen::Generator gen(spec);
  cv::Mat frame, small;
  for (int f = 0; f < gen.frame_count(); ++f) {
    gen.render(f, frame);
    cv::resize(frame, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    const lgmd::FrameResult& r = model.process(small.ptr<uint8_t>(0), uint32_t(small.step[0]));
    run.frames.push_back(r);
    run.max_kappa = std::max(run.max_kappa, r.kappa);
    if (r.collision && run.first_collision < 0) run.first_collision = f;
  }
  return run;
}

}  // namespace lgmd_test
