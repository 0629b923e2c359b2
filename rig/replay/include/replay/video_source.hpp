#pragma once
// Host-only: frames of anything OpenCV reads (avi, mp4, an image-sequence
// pattern such as "frames/%04d.png"), as 8-bit luminance at the model size.
// Colour frames are converted with cv::COLOR_BGR2GRAY (ITU-R BT.601 luma),
// then resized with cv::INTER_AREA (pixel-area averaging, as a camera bins).
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>

namespace replay {

class VideoSource {
 public:
  // False with `error` naming the path when it is missing or unreadable.
  bool open(const std::string& path, int width, int height, std::string& error);
  // Next frame as CV_8UC1 width x height (continuous); false at the end.
  bool next(cv::Mat& luminance);
  // The container's frame rate, or 0 when it reports none.
  double fps() const { return fps_; }
  uint32_t frames_read() const { return frames_; }

 private:
  cv::VideoCapture capture_;
  cv::Mat raw_, gray_;
  int width_ = 0, height_ = 0;
  double fps_ = 0.0;
  uint32_t frames_ = 0;
};

// Any frame to 8-bit luminance of the given size (the conversion above).
void to_luminance(const cv::Mat& frame, int width, int height, cv::Mat& gray_scratch,
                  cv::Mat& out);

}  // namespace replay
