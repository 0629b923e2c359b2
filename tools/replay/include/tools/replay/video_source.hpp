#pragma once
// Host-only: frames of anything OpenCV reads (avi, mp4, an image-sequence
// pattern such as "frames/%04d.png"), as 8-bit luminance at the model size.
// Colour frames are converted with cv::COLOR_BGR2GRAY (ITU-R BT.601 luma),
// then resized with cv::INTER_AREA (pixel-area averaging, as a camera bins),
// or with Resample::camera the detector firmware's own integer box filter
// (detector/luma_downsample.hpp), so that frames a trial recorded from the
// 160x120 camera replay exactly as the board saw them.
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <cstdint>
#include <string>

namespace tools::replay {

enum class Resample : uint8_t {
  area,    // cv::INTER_AREA: any input size
  camera,  // the detector firmware's box filter: inputs up to 160 px wide (the camera mode)
};

class VideoSource {
 public:
  // False with `error` naming the path when it is missing or unreadable.
  bool open(const std::string& path, int width, int height, std::string& error,
            Resample resample = Resample::area);
  // Next frame as CV_8UC1 width x height (continuous); false at the end, or
  // on a frame the resampler cannot take (error() then says which and why).
  bool next(cv::Mat& luminance);
  const std::string& error() const { return error_; }
  // The container's frame rate, or 0 when it reports none.
  double fps() const { return fps_; }
  uint32_t frames_read() const { return frames_; }
  // The frame count the container declares, or 0 when it declares none
  // (image sequences, some streams). Fewer frames read than this means the
  // file is truncated or damaged.
  uint32_t frames_declared() const { return declared_frames_; }
  // Empty, or a warning naming both counts when the reader stopped short.
  std::string shortfall() const;

 private:
  cv::VideoCapture capture_;
  cv::Mat raw_, gray_;
  int width_ = 0, height_ = 0;
  Resample resample_ = Resample::area;
  double fps_ = 0.0;
  uint32_t frames_ = 0;
  uint32_t declared_frames_ = 0;
  std::string error_;
};

// Any frame to 8-bit luminance of the given size (the conversion above).
// False with `error` only for Resample::camera on a frame it cannot take
// (wider than 160 px, or smaller than the model).
bool to_luminance(const cv::Mat& frame, int width, int height, cv::Mat& gray_scratch,
                  cv::Mat& out, Resample resample, std::string& error);
void to_luminance(const cv::Mat& frame, int width, int height, cv::Mat& gray_scratch,
                  cv::Mat& out);

}  // namespace tools::replay
