#include "rig/trial/detector_peripherals.hpp"

#include <cmath>
#include <stdexcept>

namespace rig::trial {

namespace {

// The sensor counts as configured once its registers select the camera
// port's mode and SCCB has been quiet for kConfigQuietUs (the firmware waits
// 1 ms after the reset before it writes the mode, so the quiet must be
// longer than that). Quiet for kConfigGiveUpUs with another mode: an error.
constexpr uint64_t kConfigQuietUs = 5'000;
constexpr uint64_t kConfigGiveUpUs = 200'000;
rig::render::CameraParams camera_params(const scenario::CameraSpec& c) {
  rig::render::CameraParams p;
  p.width_px = DetectorPeripherals::kSensorWidth;
  p.height_px = DetectorPeripherals::kSensorHeight;
  p.horizontal_fov_rad = c.horizontal_fov_deg * M_PI / 180.0;
  p.mount_position_body_m = {c.mount_offset_m[0], c.mount_offset_m[1], c.mount_offset_m[2]};
  p.fps = c.fps;
  return p;
}

}  // namespace

DetectorPeripherals::DetectorPeripherals(const scenario::CameraSpec& camera,
                                         const world::World& world, std::ostream& candump,
                                         const std::string& shm_name)
    : renderer_(world, camera_params(camera)),
      candump_(candump, "det_sensors"),
      port_(rendered_, emulators::camera::InjectorOptions{}, shm_name, &candump_) {}

bool DetectorPeripherals::poll_configuration(uint64_t now_us, std::string& error) {
  const emulators::camera::Ov7670& sensor = port_.sensor();
  if (port_.injector().started()) return true;
  if (sensor.stats().resets == 0 || now_us < sensor.last_access_us() + kConfigQuietUs)
    return true;  // not configured yet
  const auto mode = sensor.mode();
  const bool ours = mode.supported && mode.width == kSensorWidth &&
                    mode.height == kSensorHeight &&
                    mode.format == emulators::camera::SensorFormat::yuv422;
  if (!ours) {
    if (now_us < sensor.last_access_us() + kConfigGiveUpUs) return true;  // still setting up
    if (!mode.supported) return true;  // a fault the firmware itself must report
    error = "lgmd-detector configured the OV7670 for " + std::to_string(mode.width) + "x" +
            std::to_string(mode.height) + ", the camera port carries 160x120 YUV422";
    return false;
  }
  if (faults_ && 2ull * faults_->faults().vsync_jitter_us >= mode.frame_period_us) {
    error = "camera.faults.vsync_jitter_us " + std::to_string(faults_->faults().vsync_jitter_us) +
            " is not below half the frame period the firmware configured (" + std::to_string(mode.frame_period_us) +
            " us): frames would change order";
    return false;
  }
  port_.injector().start(now_us);
  return true;
}

int64_t DetectorPeripherals::vsync_offset_us() const {
  return faults_ ? faults_->vsync_offset_us(port_.injector().frames_rendered()) : 0;
}

uint64_t DetectorPeripherals::next_frame_us() const {
  // Never negative: the nominal VSYNC is at least one period (> 2 * jitter) after the start.
  return static_cast<uint64_t>(static_cast<int64_t>(port_.injector().next_due_us()) + vsync_offset_us());
}

bool DetectorPeripherals::deliver_frame(const world::TrueState& state,
                                        rig::endpoint::FirmwareEndpoint* detector) {
  const int64_t offset_us = vsync_offset_us();
  const uint64_t vsync_us = next_frame_us();
  renderer_.render_into(rig::render::Pose{state.position_m, state.attitude}, image_);
  const bool dropped = faults_ && !faults_->apply(vsync_us, image_, offset_us);
  rendered_.push(image_);
  emulators::camera::SensorMode mode;
  if (dropped) {  // lost before the camera port: the schedule moves on, the firmware gets nothing
    std::vector<uint8_t> lost;
    return port_.injector().render(lost, mode) == emulators::camera::InjectOutcome::frame;
  }
  return port_.deliver_next(detector, mode, offset_us) == emulators::camera::InjectOutcome::frame;
}

}  // namespace rig::trial
