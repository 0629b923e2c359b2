#pragma once
// The camera's luminance at the model's size: a box filter in integers.
//
// Camera pixel (cx, cy) of a Wc x Hc frame belongs to model pixel
// (floor(cx*Wm/Wc), floor(cy*Hm/Hc)); each model pixel is the rounded mean of
// the camera pixels that belong to it. Every camera pixel counts exactly once
// (area binning, no aliasing of a real scene), and a frame whose Wc/Wm and
// Hc/Hm blocks are uniform passes through unchanged: the rounded mean of equal
// values is that value. The video injector's "replicate" optics relies on
// that to put a replay-sized frame through the firmware bit for bit.
//
// Fixed memory (no heap): up to kMaxSourceWidth x any height in, up to
// kMaxModelWidth wide out.
#include <cstddef>
#include <cstdint>

namespace detector {

class LumaDownsampler {
 public:
  static constexpr uint16_t kMaxSourceWidth = 160;  // QQVGA, the camera mode
  static constexpr uint16_t kMaxModelWidth = 160;

  // False when a size is 0, the model is larger than the source, or a width
  // is above its maximum.
  bool configure(uint16_t src_w, uint16_t src_h, uint16_t dst_w, uint16_t dst_h);

  // src: luminance byte of pixel (x, y) at src + y*stride_bytes + x*step_bytes
  // (step 2 reads the Y bytes of YUYV in place). dst: dst_w*dst_h bytes.
  void run(const uint8_t* src, uint32_t stride_bytes, uint32_t step_bytes, uint8_t* dst) const;

  bool configured() const { return configured_; }

 private:
  uint16_t src_w_ = 0, src_h_ = 0, dst_w_ = 0, dst_h_ = 0;
  bool configured_ = false;
  uint16_t column_of_[kMaxSourceWidth] = {};
  uint8_t columns_in_[kMaxModelWidth] = {};
  mutable uint32_t acc_[kMaxModelWidth] = {};
};

}  // namespace detector
