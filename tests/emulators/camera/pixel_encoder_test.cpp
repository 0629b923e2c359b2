#include "emulators/camera/pixel_encoder.hpp"

#include <gtest/gtest.h>

namespace emulators::camera {
namespace {

SensorMode yuv_mode(YuvOrder order) {
  SensorMode m;
  m.supported = true;
  m.width = 4;
  m.height = 2;
  m.format = SensorFormat::yuv422;
  m.yuv_order = order;
  m.frame_period_us = 33320;
  return m;
}

cv::Mat grey_ramp() {
  cv::Mat g(2, 4, CV_8UC1);
  for (int i = 0; i < 8; ++i) g.data[i] = static_cast<uint8_t>(10 * i + 5);
  return g;
}

TEST(PixelEncoder, GreyInYuyvPutsLumaOnEvenBytes) {
  std::vector<uint8_t> out;
  encode_frame(grey_ramp(), yuv_mode(YuvOrder::yuyv), out);
  ASSERT_EQ(out.size(), 16u);
  const std::vector<uint8_t> line0 = {5, 128, 15, 128, 25, 128, 35, 128};
  EXPECT_EQ(std::vector<uint8_t>(out.begin(), out.begin() + 8), line0);
  EXPECT_EQ(out[8], 45);
  EXPECT_EQ(out[14], 75);
}

TEST(PixelEncoder, UyvyPutsLumaOnOddBytes) {
  std::vector<uint8_t> out;
  encode_frame(grey_ramp(), yuv_mode(YuvOrder::uyvy), out);
  EXPECT_EQ(out[0], 128);
  EXPECT_EQ(out[1], 5);
  EXPECT_EQ(out[3], 15);
}

TEST(PixelEncoder, BgrChromaFollowsColour) {
  cv::Mat red(2, 4, CV_8UC3, cv::Scalar(0, 0, 255));
  std::vector<uint8_t> out;
  encode_frame(red, yuv_mode(YuvOrder::yuyv), out);
  EXPECT_NEAR(out[0], 76, 1);   // 0.299 * 255
  EXPECT_LT(out[1], 128);       // U of red is below neutral
  EXPECT_GT(out[3], 128);       // V of red is above neutral
}

TEST(PixelEncoder, Rgb565HighByteFirst) {
  SensorMode m = yuv_mode(YuvOrder::yuyv);
  m.format = SensorFormat::rgb565;
  cv::Mat white(2, 4, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<uint8_t> out;
  encode_frame(white, m, out);
  EXPECT_EQ(out[0], 0xFF);
  EXPECT_EQ(out[1], 0xFF);
  cv::Mat blue(2, 4, CV_8UC3, cv::Scalar(255, 0, 0));
  encode_frame(blue, m, out);
  EXPECT_EQ(out[0], 0x00);
  EXPECT_EQ(out[1], 0x1F);
}

TEST(PixelEncoder, SizeMismatchIsAnError) {
  std::vector<uint8_t> out;
  cv::Mat g(3, 4, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(encode_frame(g, yuv_mode(YuvOrder::yuyv), out), std::invalid_argument);
}

}  // namespace
}  // namespace emulators::camera
