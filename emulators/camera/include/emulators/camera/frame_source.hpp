#pragma once
// Where the camera's scene comes from: a video file or image sequence
// (OpenCV), or images the rig hands over one by one (rig/render's views of
// the Bullet world). Every source yields 8-bit images, grey (CV_8UC1) or BGR
// (CV_8UC3), of any size; the stimulus injector turns them into what the
// sensor streams.
#include <deque>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace emulators::camera {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next scene image; false when the source has no more.
  virtual bool next(cv::Mat& out) = 0;
  // Back to the first image, for looped playback; false if the source cannot.
  virtual bool rewind() = 0;
  // For messages: the file, pattern or producer.
  virtual std::string name() const = 0;
};

// A video file (anything OpenCV's videoio reads: avi, mp4) or an image
// sequence pattern such as "frames/img_%04d.png". The constructor throws
// std::runtime_error naming the path when it cannot be opened or holds no
// frame, so a bad stimulus is reported before any trial starts.
class VideoFileSource final : public FrameSource {
 public:
  explicit VideoFileSource(std::string path);
  bool next(cv::Mat& out) override;
  bool rewind() override;
  std::string name() const override { return path_; }
  // Frame rate the file declares (0 if none); playback uses the camera's rate.
  double declared_fps() const { return declared_fps_; }

 private:
  bool open();
  std::string path_;
  cv::VideoCapture capture_;
  double declared_fps_ = 0.0;
  bool first_pending_ = false;
  cv::Mat first_;
};

// Frames pushed by a producer (the rig's renderer): push() before the camera
// needs the frame; next() hands them over in order. Not rewindable.
class PushedFrameSource final : public FrameSource {
 public:
  explicit PushedFrameSource(std::string producer) : producer_(std::move(producer)) {}
  // Throws std::invalid_argument for an image that is not 8-bit grey or BGR.
  void push(const cv::Mat& image);
  size_t pending() const { return queue_.size(); }
  bool next(cv::Mat& out) override;
  bool rewind() override { return false; }
  std::string name() const override { return producer_; }

 private:
  std::string producer_;
  std::deque<cv::Mat> queue_;
};

}  // namespace emulators::camera
