#pragma once
// A naive whole-frame reference of docs/lgmd_model.md for the layer tests:
// double precision, full-frame arrays, literal 2-D convolutions with zero
// borders. Written independently of lgmd/src (no row rings, no integer
// ring sums) so that agreement means something.
#include <cmath>
#include <cstdint>
#include <vector>

#include "lgmd/subfield.hpp"

namespace lgmd_test {

struct ReferenceFrame {
  double k0 = 0, sub[4] = {0, 0, 0, 0};  // indexed by lgmd::Subfield
  double omega = 0, ffi = 0, max_abs_ce = 0;
};

class ReferenceModel {
 public:
  ReferenceModel(int w, int h, double w_i = 0.3, double c_w = 4, double delta_c = 0.01,
                 double c_de = 0.5, double t_de = 15)
      : w_(w), h_(h), w_i_(w_i), c_w_(c_w), delta_c_(delta_c), c_de_(c_de), t_de_(t_de) {}

  ReferenceFrame step(const std::vector<uint8_t>& lum) {
    const size_t n = static_cast<size_t>(w_) * h_;
    std::vector<double> p(n, 0.0);
    if (!prev_lum_.empty())
      for (size_t i = 0; i < n; ++i) p[i] = double(lum[i]) - double(prev_lum_[i]);
    if (prev_p_.empty()) prev_p_.assign(n, 0.0);
    static const double r8 = 1 / std::sqrt(8.0), r5 = 1 / std::sqrt(5.0), r2 = 1 / std::sqrt(2.0);
    const double mask[5][5] = {{r8, r5, 0.5, r5, r8}, {r5, r2, 1, r2, r5}, {0.5, 1, 0, 1, 0.5},
                               {r5, r2, 1, r2, r5}, {r8, r5, 0.5, r5, r8}};
    std::vector<double> s(n), ce(n);
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        double inh = 0;
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx) {
            const int yy = y + dy, xx = x + dx;
            if (yy >= 0 && yy < h_ && xx >= 0 && xx < w_)
              inh += prev_p_[idx(xx, yy)] * 0.25 * mask[dy + 2][dx + 2];
          }
        s[idx(x, y)] = p[idx(x, y)] - w_i_ * inh;
      }
    ReferenceFrame out;
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        double sum = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int yy = y + dy, xx = x + dx;
            if (yy >= 0 && yy < h_ && xx >= 0 && xx < w_) sum += s[idx(xx, yy)];
          }
        ce[idx(x, y)] = sum / 9.0;
        out.max_abs_ce = std::max(out.max_abs_ce, std::fabs(ce[idx(x, y)]));
      }
    out.omega = delta_c_ + out.max_abs_ce / c_w_;
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const double g = s[idx(x, y)] * ce[idx(x, y)] / out.omega;
        const double gt = g * c_de_ >= t_de_ ? g : 0.0;
        out.k0 += std::fabs(gt);
        out.sub[static_cast<int>(lgmd::subfield_of(x, y, w_, h_))] += std::fabs(gt);
      }
    double sum_abs = 0;
    for (double v : prev_p_) sum_abs += std::fabs(v);
    out.ffi = sum_abs / double(n);
    prev_p_ = p;
    prev_lum_ = lum;
    return out;
  }

 private:
  size_t idx(int x, int y) const { return static_cast<size_t>(y) * w_ + x; }
  int w_, h_;
  double w_i_, c_w_, delta_c_, c_de_, t_de_;
  std::vector<uint8_t> prev_lum_;
  std::vector<double> prev_p_;
};

}  // namespace lgmd_test
