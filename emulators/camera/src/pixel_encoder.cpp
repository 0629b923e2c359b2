#include "emulators/camera/pixel_encoder.hpp"

#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace emulators::camera {

namespace {

void put_yuv_pair(uint8_t* p, YuvOrder order, uint8_t y0, uint8_t y1, uint8_t u, uint8_t v) {
  switch (order) {
    case YuvOrder::yuyv: p[0] = y0; p[1] = u; p[2] = y1; p[3] = v; break;
    case YuvOrder::yvyu: p[0] = y0; p[1] = v; p[2] = y1; p[3] = u; break;
    case YuvOrder::uyvy: p[0] = u; p[1] = y0; p[2] = v; p[3] = y1; break;
    case YuvOrder::vyuy: p[0] = v; p[1] = y0; p[2] = u; p[3] = y1; break;
  }
}

void put_rgb565(uint8_t* p, uint8_t r, uint8_t g, uint8_t b) {
  const uint16_t px = static_cast<uint16_t>(((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3));
  p[0] = static_cast<uint8_t>(px >> 8);
  p[1] = static_cast<uint8_t>(px & 0xFF);
}

}  // namespace

void encode_frame(const cv::Mat& image, const SensorMode& mode, std::vector<uint8_t>& out) {
  if (!mode.supported) throw std::invalid_argument("encode_frame: sensor mode not supported");
  if (image.cols != mode.width || image.rows != mode.height)
    throw std::invalid_argument("encode_frame: image is " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + ", sensor streams " +
                                std::to_string(mode.width) + "x" + std::to_string(mode.height));
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw std::invalid_argument("encode_frame: image is not 8-bit grey or BGR");
  if (mode.format == SensorFormat::yuv422 && (mode.width % 2) != 0)
    throw std::invalid_argument("encode_frame: YUV422 needs an even line width");

  const bool bgr = image.channels() == 3;
  cv::Mat grey = image, yuv;
  if (bgr) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(image, yuv, cv::COLOR_BGR2YUV);
  }
  out.resize(size_t{mode.width} * mode.height * 2);
  for (int y = 0; y < image.rows; ++y) {
    uint8_t* line = out.data() + size_t(y) * mode.width * 2;
    const uint8_t* g = grey.ptr<uint8_t>(y);
    if (mode.format == SensorFormat::yuv422) {
      for (int x = 0; x < image.cols; x += 2) {
        uint8_t u = 128, v = 128;
        if (bgr) {
          const cv::Vec3b a = yuv.at<cv::Vec3b>(y, x), b = yuv.at<cv::Vec3b>(y, x + 1);
          u = static_cast<uint8_t>((a[1] + b[1] + 1) / 2);
          v = static_cast<uint8_t>((a[2] + b[2] + 1) / 2);
        }
        put_yuv_pair(line + size_t(x) * 2, mode.yuv_order, g[x], g[x + 1], u, v);
      }
    } else {
      for (int x = 0; x < image.cols; ++x) {
        if (bgr) {
          const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
          put_rgb565(line + size_t(x) * 2, c[2], c[1], c[0]);
        } else {
          put_rgb565(line + size_t(x) * 2, g[x], g[x], g[x]);
        }
      }
    }
  }
}

}  // namespace emulators::camera
