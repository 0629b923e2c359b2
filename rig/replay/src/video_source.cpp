#include "replay/video_source.hpp"

#include <filesystem>
#include <opencv2/imgproc.hpp>

namespace replay {

void to_luminance(const cv::Mat& frame, int width, int height, cv::Mat& gray, cv::Mat& out) {
  const cv::Mat* src = &frame;
  if (frame.channels() == 3) {
    cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    src = &gray;
  } else if (frame.channels() == 4) {
    cv::cvtColor(frame, gray, cv::COLOR_BGRA2GRAY);
    src = &gray;
  }
  cv::Mat eight;
  if (src->depth() != CV_8U) {
    src->convertTo(eight, CV_8U, src->depth() == CV_16U ? 1.0 / 257.0 : 1.0);
    src = &eight;
  }
  if (src->cols == width && src->rows == height) {
    src->copyTo(out);
  } else {
    cv::resize(*src, out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  }
}

bool VideoSource::open(const std::string& path, int width, int height, std::string& error) {
  width_ = width;
  height_ = height;
  frames_ = 0;
  const bool is_pattern = path.find('%') != std::string::npos;
  if (!is_pattern && !std::filesystem::exists(path)) {
    error = path + ": no such file";
    return false;
  }
  if (!is_pattern && std::filesystem::is_directory(path)) {
    error = path + ": is a directory (give a video file or a pattern like dir/%04d.png)";
    return false;
  }
  if (!capture_.open(path, cv::CAP_ANY) || !capture_.isOpened()) {
    error = path + ": OpenCV cannot read it as a video or image sequence";
    return false;
  }
  fps_ = capture_.get(cv::CAP_PROP_FPS);
  if (!(fps_ >= 1.0 && fps_ <= 1000.0)) fps_ = 0.0;
  return true;
}

bool VideoSource::next(cv::Mat& luminance) {
  if (!capture_.read(raw_) || raw_.empty()) return false;
  to_luminance(raw_, width_, height_, gray_, luminance);
  ++frames_;
  return true;
}

}  // namespace replay
