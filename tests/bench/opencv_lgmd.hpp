#pragma once
// A plain OpenCV version of the C-LGMD equations (docs/lgmd_model.md), one
// whole-frame operation per layer (cv::filter2D, cv::boxFilter, ...): the
// baseline lgmd-bench compares the library against, in the benchmark only.
#include <opencv2/core.hpp>

#include "lgmd/params.hpp"

namespace bench {

struct OpencvResult {
  double sub[4] = {0, 0, 0, 0};  // U0, D0, L0, R0
  double k0 = 0, kappa = 0, ffi = 0;
};

class OpencvLgmd {
 public:
  OpencvLgmd(const lgmd::Params& params, int width, int height);
  const OpencvResult& process(const cv::Mat& luminance);  // CV_8UC1

 private:
  lgmd::Params prm_;
  int w_, h_;
  bool first_ = true;
  cv::Mat mask_i_, prev_lum_, p_, p_prev_, inh_, s_, ce_, g_, gs_, keep_, gt_;
  cv::Mat sub_mask_[4];
  int sub_count_[4] = {0, 0, 0, 0};
  OpencvResult out_;
};

}  // namespace bench
