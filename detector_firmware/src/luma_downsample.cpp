#include "detector/luma_downsample.hpp"

namespace detector {

bool LumaDownsampler::configure(uint16_t src_w, uint16_t src_h, uint16_t dst_w, uint16_t dst_h) {
  configured_ = false;
  if (src_w == 0 || src_h == 0 || dst_w == 0 || dst_h == 0) return false;
  if (dst_w > src_w || dst_h > src_h) return false;
  if (src_w > kMaxSourceWidth || dst_w > kMaxModelWidth) return false;
  // A column count must fit its uint8_t: src/dst < 256 always holds here.
  for (uint16_t m = 0; m < dst_w; ++m) columns_in_[m] = 0;
  for (uint16_t cx = 0; cx < src_w; ++cx) {
    const auto m = static_cast<uint16_t>((uint32_t{cx} * dst_w) / src_w);
    column_of_[cx] = m;
    ++columns_in_[m];
  }
  src_w_ = src_w;
  src_h_ = src_h;
  dst_w_ = dst_w;
  dst_h_ = dst_h;
  configured_ = true;
  return true;
}

void LumaDownsampler::run(const uint8_t* src, uint32_t stride_bytes, uint32_t step_bytes,
                          uint8_t* dst) const {
  if (!configured_) return;
  uint16_t cy = 0;
  for (uint16_t my = 0; my < dst_h_; ++my) {
    for (uint16_t m = 0; m < dst_w_; ++m) acc_[m] = 0;
    uint32_t rows = 0;
    // The camera rows that belong to model row my, in order.
    while (cy < src_h_ && (uint32_t{cy} * dst_h_) / src_h_ == my) {
      const uint8_t* line = src + size_t{cy} * stride_bytes;
      for (uint16_t cx = 0; cx < src_w_; ++cx) acc_[column_of_[cx]] += line[size_t{cx} * step_bytes];
      ++rows;
      ++cy;
    }
    uint8_t* out = dst + size_t{my} * dst_w_;
    for (uint16_t m = 0; m < dst_w_; ++m) {
      const uint32_t n = rows * columns_in_[m];
      out[m] = static_cast<uint8_t>((acc_[m] + n / 2) / n);
    }
  }
}

}  // namespace detector
