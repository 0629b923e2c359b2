#include "emulators/camera/frame_source.hpp"

#include <filesystem>
#include <stdexcept>

namespace emulators::camera {

namespace {

bool is_pattern(const std::string& path) { return path.find('%') != std::string::npos; }

void check_image(const cv::Mat& m, const std::string& where) {
  if (m.empty() || m.depth() != CV_8U || (m.channels() != 1 && m.channels() != 3))
    throw std::invalid_argument(where + ": frame is not an 8-bit grey or BGR image");
}

}  // namespace

VideoFileSource::VideoFileSource(std::string path) : path_(std::move(path)) {
  if (!is_pattern(path_)) {
    std::error_code ec;
    if (!std::filesystem::exists(path_, ec))
      throw std::runtime_error("video '" + path_ + "': no such file");
    if (std::filesystem::is_directory(path_, ec))
      throw std::runtime_error("video '" + path_ + "': is a directory, not a video or pattern");
  }
  if (!open()) throw std::runtime_error("video '" + path_ + "': OpenCV cannot open it");
  declared_fps_ = capture_.get(cv::CAP_PROP_FPS);
  // Read the first frame now: an unreadable or empty file fails here, with its name.
  if (!capture_.read(first_) || first_.empty())
    throw std::runtime_error("video '" + path_ + "': no readable frame");
  check_image(first_, "video '" + path_ + "' frame 0");
  first_pending_ = true;
}

bool VideoFileSource::open() {
  capture_.release();
  if (is_pattern(path_)) return capture_.open(path_, cv::CAP_IMAGES) && capture_.isOpened();
  // FFmpeg first: it reads the shared avi/mp4 stimuli and is deterministic;
  // the other backends (GStreamer) only when it declines.
  if (capture_.open(path_, cv::CAP_FFMPEG) && capture_.isOpened()) return true;
  return capture_.open(path_, cv::CAP_ANY) && capture_.isOpened();
}

bool VideoFileSource::next(cv::Mat& out) {
  if (first_pending_) {
    first_pending_ = false;
    out = first_.clone();
    return true;
  }
  cv::Mat frame;
  if (!capture_.read(frame) || frame.empty()) return false;
  check_image(frame, "video '" + path_ + "'");
  out = frame;
  return true;
}

bool VideoFileSource::rewind() {
  // Reopening is exact for every backend; seeking to frame 0 is not for all codecs.
  if (!open()) return false;
  first_pending_ = false;
  return true;
}

void PushedFrameSource::push(const cv::Mat& image) {
  check_image(image, producer_);
  queue_.push_back(image.clone());
}

bool PushedFrameSource::next(cv::Mat& out) {
  if (queue_.empty()) return false;
  out = queue_.front();
  queue_.pop_front();
  return true;
}

}  // namespace emulators::camera
