#pragma once
// The video stimulus injector: fills the detector's DCMI port with what the
// emulated OV7670 would stream while looking at a scene, in simulated time.
//
// Per camera frame: take the next scene image from a FrameSource (looping if
// asked), apply the test's scene options (crop, then shift, then exposure
// gain), project it onto the sensor at the size the firmware configured
// (Optics), and encode it in the configured pixel format and byte order
// (pixel_encoder.hpp). One scene image per camera frame: a video plays at the
// camera's frame rate, whatever rate the file declares, so camera frame k
// shows video frame k (what lgmd-replay processes as its frame k).
//
// Schedule: start(t0) puts frame k's VSYNC at t0 + (k+1) * frame period of the
// sensor's mode. Nothing is delivered while the sensor is not streaming (fault
// knob) or its mode is not one the emulator models; the caller sees why.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "emulators/bus/targets.hpp"
#include "emulators/camera/frame_source.hpp"
#include "emulators/camera/ov7670.hpp"

namespace emulators::camera {

enum class Optics : uint8_t {
  // The lens images the whole scene onto the sensor: cv::resize with
  // INTER_AREA (same size: unchanged). For videos and rendered views.
  area = 0,
  // Each sensor pixel (cx, cy) shows scene pixel (floor(cx*Ws/Wc),
  // floor(cy*Hs/Hc)); the scene must not be larger than the sensor output.
  // A scene already at the model size then reaches the model unchanged
  // through the firmware's box down-sampling (detector_firmware/downsample.hpp):
  // the open-loop trial uses this to compare against lgmd-replay bit for bit.
  replicate = 1,
};

struct InjectorOptions {
  uint32_t loops = 1;          // times the source is played; 0 = forever
  cv::Rect crop{};             // in source pixels; empty = whole image
  int shift_x_px = 0;          // scene offset after the crop, in source pixels:
  int shift_y_px = 0;          //   content moves right/down; edges are replicated
  double gain = 1.0;           // exposure: luminance (or BGR) times gain, saturated; 0..16
  Optics optics = Optics::area;
};

enum class InjectOutcome : uint8_t {
  frame = 0,            // bytes hold the next frame
  end_of_stimulus,      // the source (and its loops) is exhausted
  sensor_not_streaming, // fault knob or absent device
  mode_unsupported,     // the registers select a mode the emulator does not model
};

class StimulusInjector {
 public:
  // Throws std::invalid_argument when an option is out of range.
  StimulusInjector(FrameSource& source, Ov7670& sensor, InjectorOptions options);

  void start(bus::TimeUs t0_us);
  bool started() const { return started_; }
  // VSYNC time of the next frame (valid after start() and while the mode is supported).
  bus::TimeUs next_due_us() const;

  // Renders the next frame the sensor streams and advances the schedule.
  // Throws std::runtime_error when a crop does not fit a source image (naming
  // the source, frame and rectangle).
  InjectOutcome render(std::vector<uint8_t>& bytes, SensorMode& mode);
  // The scene image after crop/shift/gain/optics of the last rendered frame.
  const cv::Mat& last_sensor_image() const { return sensor_image_; }

  uint32_t frames_rendered() const { return frames_rendered_; }
  uint32_t loops_started() const { return loops_started_; }
  // Why the last render() did not give a frame.
  const std::string& last_reason() const { return reason_; }

 private:
  bool next_scene(cv::Mat& scene);
  cv::Mat apply_scene_options(const cv::Mat& scene) const;
  cv::Mat project(const cv::Mat& scene, const SensorMode& mode) const;

  FrameSource& source_;
  Ov7670& sensor_;
  InjectorOptions options_;
  bool started_ = false;
  bus::TimeUs t0_us_ = 0;
  bus::TimeUs elapsed_us_ = 0;  // sum of the periods of the frames rendered
  uint32_t frames_rendered_ = 0;
  uint32_t source_frame_ = 0;   // index within the current loop
  uint32_t loops_started_ = 1;
  cv::Mat sensor_image_;
  std::string reason_;
};

}  // namespace emulators::camera
