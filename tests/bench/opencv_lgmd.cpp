#include "opencv_lgmd.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "lgmd/subfield.hpp"

namespace bench {

OpencvLgmd::OpencvLgmd(const lgmd::Params& params, int width, int height)
    : prm_(params), w_(width), h_(height) {
  const float r8 = 1 / std::sqrt(8.0f), r5 = 1 / std::sqrt(5.0f), r2 = 1 / std::sqrt(2.0f);
  const float m[25] = {r8, r5, 0.5f, r5, r8, r5, r2, 1, r2, r5, 0.5f, 1, 0, 1, 0.5f,
                       r5, r2, 1,    r2, r5, r8, r5, 0.5f, r5, r8};
  mask_i_ = cv::Mat(5, 5, CV_32F, const_cast<float*>(m)).clone() * 0.25f;
  for (int i = 0; i < 4; ++i) sub_mask_[i] = cv::Mat::zeros(height, width, CV_8U);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int s = static_cast<int>(lgmd::subfield_of(x, y, width, height));
      sub_mask_[s].at<uint8_t>(y, x) = 255;
      ++sub_count_[s];
    }
  p_prev_ = cv::Mat::zeros(height, width, CV_32F);
}

const OpencvResult& OpencvLgmd::process(const cv::Mat& lum) {
  if (first_) {
    lum.copyTo(prev_lum_);
    first_ = false;
  }
  cv::subtract(lum, prev_lum_, p_, cv::noArray(), CV_32F);                       // P
  cv::filter2D(p_prev_, inh_, CV_32F, mask_i_, cv::Point(-1, -1), 0, cv::BORDER_CONSTANT);  // I
  cv::scaleAdd(inh_, -prm_.w_i, p_, s_);                                           // S
  cv::boxFilter(s_, ce_, CV_32F, cv::Size(3, 3), cv::Point(-1, -1), true, cv::BORDER_CONSTANT);  // Ce
  const double max_abs_ce = cv::norm(ce_, cv::NORM_INF);
  const double omega = prm_.delta_c + max_abs_ce / prm_.c_w;
  cv::multiply(s_, ce_, g_, 1.0 / omega);                                        // G
  cv::multiply(g_, cv::Scalar(prm_.c_de), gs_);
  cv::compare(gs_, cv::Scalar(prm_.t_de), keep_, cv::CMP_GE);                      // G~
  gt_.create(g_.size(), CV_32F);
  gt_.setTo(0);
  g_.copyTo(gt_, keep_);
  out_.k0 = 0;
  for (int i = 0; i < 4; ++i) {
    out_.sub[i] = sub_count_[i] ? cv::mean(gt_, sub_mask_[i])[0] * sub_count_[i] : 0.0;
    out_.k0 += out_.sub[i];
  }
  const double n = double(w_) * h_;
  out_.ffi = cv::norm(p_prev_, cv::NORM_L1) / n;                                 // FFI
  const double x = (std::sqrt(out_.k0 / n) - prm_.c1) / prm_.c2;
  out_.kappa = x > 0 ? 255.0 * std::tanh(x) : 0.0;
  lum.copyTo(prev_lum_);
  std::swap(p_, p_prev_);
  return out_;
}

}  // namespace bench
