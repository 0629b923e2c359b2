#include "tools/replay/video_source.hpp"

#include <filesystem>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>

#include "detector/luma_downsample.hpp"

namespace tools::replay {

void to_luminance(const cv::Mat& frame, int width, int height, cv::Mat& gray, cv::Mat& out) {
  std::string unused;
  to_luminance(frame, width, height, gray, out, Resample::area, unused);
}

bool to_luminance(const cv::Mat& frame, int width, int height, cv::Mat& gray, cv::Mat& out,
                  Resample resample, std::string& error) {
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
  } else if (resample == Resample::camera) {
    detector::LumaDownsampler box;
    if (!box.configure(static_cast<uint16_t>(src->cols), static_cast<uint16_t>(src->rows),
                       static_cast<uint16_t>(width), static_cast<uint16_t>(height))) {
      error = "--resample camera takes frames up to " +
              std::to_string(detector::LumaDownsampler::kMaxSourceWidth) +
              " px wide and at least the model size; this one is " + std::to_string(src->cols) +
              "x" + std::to_string(src->rows);
      return false;
    }
    out.create(height, width, CV_8UC1);
    box.run(src->ptr<uint8_t>(0), static_cast<uint32_t>(src->step[0]), 1, out.ptr<uint8_t>(0));
  } else {
    cv::resize(*src, out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  }
  return true;
}

bool VideoSource::open(const std::string& path, int width, int height, std::string& error,
                       Resample resample) {
  width_ = width;
  height_ = height;
  resample_ = resample;
  frames_ = 0;
  declared_frames_ = 0;
  error_.clear();
  const bool is_pattern = path.find('%') != std::string::npos;
  if (!is_pattern && !std::filesystem::exists(path)) {
    error = path + ": no such file";
    return false;
  }
  if (!is_pattern && std::filesystem::is_directory(path)) {
    error = path + ": is a directory (give a video file or a pattern like dir/%04d.png)";
    return false;
  }
  {
    // OpenCV's backends (GStreamer first, on Debian) print their own
    // warnings on stderr for a file they cannot read, ahead of the error
    // below: silence them while opening. A file goes to FFmpeg, a pattern
    // to the image-sequence reader; any other backend only when both fail.
    const auto previous = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    bool opened = capture_.open(path, is_pattern ? cv::CAP_IMAGES : cv::CAP_FFMPEG) && capture_.isOpened();
    if (!opened) opened = capture_.open(path, cv::CAP_ANY) && capture_.isOpened();
    cv::utils::logging::setLogLevel(previous);
    if (!opened) {
      error = path + ": OpenCV cannot read it as a video or image sequence";
      return false;
    }
  }
  // What the container says it holds (0 when it does not say): a reader
  // that stops short of it has a truncated or damaged file.
  const double declared = capture_.get(cv::CAP_PROP_FRAME_COUNT);
  declared_frames_ = !is_pattern && declared >= 1.0 && declared < 1e9 ? static_cast<uint32_t>(declared) : 0;
  fps_ = capture_.get(cv::CAP_PROP_FPS);
  if (!(fps_ >= 1.0 && fps_ <= 1000.0)) fps_ = 0.0;
  if (resample == Resample::camera) {
    const auto w = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
    const auto h = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
    if (w > detector::LumaDownsampler::kMaxSourceWidth || w < width || h < height) {
      error = path + ": --resample camera takes frames " + std::to_string(width) + "x" +
              std::to_string(height) + " to " +
              std::to_string(detector::LumaDownsampler::kMaxSourceWidth) + " px wide (the camera mode); these are " +
              std::to_string(w) + "x" + std::to_string(h);
      return false;
    }
  }
  return true;
}

std::string VideoSource::shortfall() const {
  if (declared_frames_ == 0 || frames_ >= declared_frames_) return {};
  return "read " + std::to_string(frames_) + " of the " + std::to_string(declared_frames_) +
         " frames its container declares (truncated or damaged?)";
}

bool VideoSource::next(cv::Mat& luminance) {
  if (!capture_.read(raw_) || raw_.empty()) return false;
  if (!to_luminance(raw_, width_, height_, gray_, luminance, resample_, error_)) {
    error_ = "frame " + std::to_string(frames_) + ": " + error_;
    return false;
  }
  ++frames_;
  return true;
}

}  // namespace tools::replay
