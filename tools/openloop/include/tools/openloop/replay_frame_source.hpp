#pragma once
// The camera's scene for a replay comparison: lgmd-replay's own video reader
// (tools::replay::VideoSource: BGR -> BT.601 grey -> INTER_AREA to the model size),
// handed to the stimulus injector, which puts it on the sensor with
// Optics::replicate. The firmware's box down-sampling then gives the model
// exactly the frame lgmd-replay gives its model.
#include <string>

#include "emulators/camera/frame_source.hpp"
#include "tools/replay/video_source.hpp"

namespace tools::openloop {

class ReplayFrameSource final : public emulators::camera::FrameSource {
 public:
  // Throws std::runtime_error naming the video when it cannot be read.
  ReplayFrameSource(std::string path, int model_width, int model_height);
  bool next(cv::Mat& out) override;
  bool rewind() override;
  std::string name() const override { return path_; }
  double fps() const { return fps_; }

 private:
  std::string path_;
  int width_, height_;
  tools::replay::VideoSource video_;
  double fps_ = 0.0;
};

}  // namespace tools::openloop
