#include "tools/openloop/replay_frame_source.hpp"

#include <stdexcept>

namespace tools::openloop {

ReplayFrameSource::ReplayFrameSource(std::string path, int model_width, int model_height)
    : path_(std::move(path)), width_(model_width), height_(model_height) {
  std::string error;
  if (!video_.open(path_, width_, height_, error)) throw std::runtime_error(error);
  fps_ = video_.fps();
}

bool ReplayFrameSource::next(cv::Mat& out) {
  cv::Mat lum;
  if (!video_.next(lum)) return false;
  out = lum.clone();
  return true;
}

bool ReplayFrameSource::rewind() {
  std::string error;
  return video_.open(path_, width_, height_, error);
}

}  // namespace tools::openloop
