#include "detector/luma_downsample.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace {

TEST(LumaDownsample, UniformBlocksPassThroughExactly) {
  // A 99x72 image replicated onto 160x120 (cx -> cx*99/160), as the
  // injector's replicate optics does, comes back unchanged.
  std::vector<uint8_t> model(99 * 72), cam(160 * 120 * 2), back(99 * 72);
  for (size_t i = 0; i < model.size(); ++i) model[i] = static_cast<uint8_t>((i * 37 + 11) & 0xFF);
  for (int cy = 0; cy < 120; ++cy)
    for (int cx = 0; cx < 160; ++cx) {
      cam[size_t(cy) * 320 + size_t(cx) * 2] = model[size_t(cy * 72 / 120) * 99 + size_t(cx * 99 / 160)];
      cam[size_t(cy) * 320 + size_t(cx) * 2 + 1] = 0x55;  // chroma, ignored
    }
  detector::LumaDownsampler d;
  ASSERT_TRUE(d.configure(160, 120, 99, 72));
  d.run(cam.data(), 320, 2, back.data());
  EXPECT_EQ(back, model);
}

TEST(LumaDownsample, AveragesEachBlockWithRounding) {
  // 4x2 -> 2x1: blocks {10, 11, 20, 21} and {0, 0, 0, 1}.
  const uint8_t src[8] = {10, 11, 0, 0, 20, 21, 0, 1};
  uint8_t out[2] = {};
  detector::LumaDownsampler d;
  ASSERT_TRUE(d.configure(4, 2, 2, 1));
  d.run(src, 4, 1, out);
  EXPECT_EQ(out[0], 16);  // 62 / 4 = 15.5 -> 16
  EXPECT_EQ(out[1], 0);   // 1 / 4 -> 0
}

TEST(LumaDownsample, RejectsUpsamplingAndZeroSizes) {
  detector::LumaDownsampler d;
  EXPECT_FALSE(d.configure(160, 120, 161, 72));
  EXPECT_FALSE(d.configure(160, 120, 99, 0));
  EXPECT_FALSE(d.configure(700, 120, 99, 72));
  EXPECT_FALSE(d.configured());
}

}  // namespace
