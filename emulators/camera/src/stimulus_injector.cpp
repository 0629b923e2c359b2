#include "emulators/camera/stimulus_injector.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "emulators/camera/pixel_encoder.hpp"

namespace emulators::camera {

namespace {

std::string rect_text(const cv::Rect& r) {
  return std::to_string(r.width) + "x" + std::to_string(r.height) + "+" + std::to_string(r.x) +
         "+" + std::to_string(r.y);
}

}  // namespace

StimulusInjector::StimulusInjector(FrameSource& source, Ov7670& sensor, InjectorOptions options)
    : source_(source), sensor_(sensor), options_(options) {
  if (!(options_.gain >= 0.0 && options_.gain <= 16.0))
    throw std::invalid_argument("injector: gain " + std::to_string(options_.gain) +
                                " outside 0..16");
  if (options_.crop.width < 0 || options_.crop.height < 0 || options_.crop.x < 0 ||
      options_.crop.y < 0)
    throw std::invalid_argument("injector: crop " + rect_text(options_.crop) + " is negative");
}

void StimulusInjector::start(bus::TimeUs t0_us) {
  started_ = true;
  t0_us_ = t0_us;
  elapsed_us_ = 0;
}

bus::TimeUs StimulusInjector::next_due_us() const {
  return t0_us_ + elapsed_us_ + sensor_.mode().frame_period_us;
}

bool StimulusInjector::next_scene(cv::Mat& scene) {
  if (source_.next(scene)) return true;
  // End of one pass: loop if asked and the source can.
  if (options_.loops != 0 && loops_started_ >= options_.loops) return false;
  if (source_frame_ == 0 || !source_.rewind()) return false;
  ++loops_started_;
  source_frame_ = 0;
  return source_.next(scene);
}

cv::Mat StimulusInjector::apply_scene_options(const cv::Mat& scene) const {
  cv::Mat img = scene;
  if (!options_.crop.empty()) {
    const cv::Rect whole(0, 0, scene.cols, scene.rows);
    if ((options_.crop & whole) != options_.crop)
      throw std::runtime_error("injector: crop " + rect_text(options_.crop) + " outside " +
                               source_.name() + " frame " + std::to_string(source_frame_) +
                               " (" + std::to_string(scene.cols) + "x" +
                               std::to_string(scene.rows) + ")");
    img = scene(options_.crop);
  }
  if (options_.shift_x_px != 0 || options_.shift_y_px != 0) {
    // Integer translation with replicated edges, exact (no interpolation).
    cv::Mat shifted(img.size(), img.type());
    const size_t px = img.elemSize();
    for (int y = 0; y < img.rows; ++y) {
      const int sy = std::clamp(y - options_.shift_y_px, 0, img.rows - 1);
      for (int x = 0; x < img.cols; ++x) {
        const int sx = std::clamp(x - options_.shift_x_px, 0, img.cols - 1);
        std::copy_n(img.ptr<uint8_t>(sy) + size_t(sx) * px, px,
                    shifted.ptr<uint8_t>(y) + size_t(x) * px);
      }
    }
    img = shifted;
  }
  if (options_.gain != 1.0) {
    cv::Mat exposed;
    img.convertTo(exposed, -1, options_.gain, 0.0);  // rounds and saturates to 0..255
    img = exposed;
  }
  return img;
}

cv::Mat StimulusInjector::project(const cv::Mat& scene, const SensorMode& mode) const {
  const cv::Size sensor(mode.width, mode.height);
  if (scene.size() == sensor) return scene.clone();
  if (options_.optics == Optics::area) {
    cv::Mat out;
    cv::resize(scene, out, sensor, 0, 0, cv::INTER_AREA);
    return out;
  }
  if (scene.cols > sensor.width || scene.rows > sensor.height)
    throw std::runtime_error("injector: replicate optics needs a scene no larger than the sensor (" +
                             std::to_string(scene.cols) + "x" + std::to_string(scene.rows) +
                             " from " + source_.name() + " > " + std::to_string(sensor.width) +
                             "x" + std::to_string(sensor.height) + ")");
  cv::Mat out(sensor, scene.type());
  const size_t px = scene.elemSize();
  for (int cy = 0; cy < sensor.height; ++cy) {
    const int sy = static_cast<int>((int64_t{cy} * scene.rows) / sensor.height);
    for (int cx = 0; cx < sensor.width; ++cx) {
      const int sx = static_cast<int>((int64_t{cx} * scene.cols) / sensor.width);
      std::copy_n(scene.ptr<uint8_t>(sy) + size_t(sx) * px, px,
                  out.ptr<uint8_t>(cy) + size_t(cx) * px);
    }
  }
  return out;
}

InjectOutcome StimulusInjector::render(std::vector<uint8_t>& bytes, SensorMode& mode) {
  mode = sensor_.mode();
  // The sensor's frame time passes whether or not a frame reaches the port.
  if (!sensor_.streaming()) {
    elapsed_us_ += mode.frame_period_us;
    reason_ = "sensor not streaming (fault knob or absent device)";
    return InjectOutcome::sensor_not_streaming;
  }
  if (!mode.supported) {
    elapsed_us_ += mode.frame_period_us;
    reason_ = "sensor mode not modelled: " + mode.why_unsupported;
    return InjectOutcome::mode_unsupported;
  }
  cv::Mat scene;
  if (!next_scene(scene)) {
    reason_ = "end of stimulus " + source_.name();
    return InjectOutcome::end_of_stimulus;
  }
  sensor_image_ = project(apply_scene_options(scene), mode);
  encode_frame(sensor_image_, mode, bytes);
  ++source_frame_;
  ++frames_rendered_;
  elapsed_us_ += mode.frame_period_us;
  sensor_.count_frame();
  reason_.clear();
  return InjectOutcome::frame;
}

}  // namespace emulators::camera
