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
constexpr uint16_t kShmSlots = 4;

rig::render::CameraParams camera_params(const scenario::CameraSpec& c) {
  rig::render::CameraParams p;
  p.width_px = DetectorPeripherals::kSensorWidth;
  p.height_px = DetectorPeripherals::kSensorHeight;
  p.horizontal_fov_rad = c.horizontal_fov_deg * M_PI / 180.0;
  p.mount_position_body_m = {c.mount_offset_m[0], c.mount_offset_m[1], c.mount_offset_m[2]};
  p.fps = c.fps;
  return p;
}

std::unique_ptr<rig::process::CameraWriter> make_shm(const std::string& name) {
  protocols::camera_shm::Layout layout;
  if (!protocols::camera_shm::make_layout(0 /* yuv422 */, DetectorPeripherals::kSensorWidth,
                                          DetectorPeripherals::kSensorHeight, kShmSlots, layout))
    throw std::runtime_error("camera shared memory: bad layout");
  std::string error;
  auto shm = rig::process::CameraWriter::create(name, layout, error);
  if (!shm) throw std::runtime_error("camera shared memory " + name + ": " + error);
  return shm;
}

}  // namespace

DetectorPeripherals::DetectorPeripherals(const scenario::CameraSpec& camera,
                                         const world::World& world, std::ostream& candump,
                                         const std::string& shm_name)
    : injector_(rendered_, sensor_, emulators::camera::InjectorOptions{}),
      renderer_(world, camera_params(camera)),
      candump_(candump, "det_sensors"),
      server_(bridge_, &candump_),
      shm_(make_shm(shm_name)) {
  bridge_.attach(server_);
  server_.i2c_bus(protocols::SensorBusId::i2c2).attach(sensor_);
}

bool DetectorPeripherals::poll_configuration(uint64_t now_us, std::string& error) {
  if (injector_.started()) return true;
  if (sensor_.stats().resets == 0 || now_us < sensor_.last_access_us() + kConfigQuietUs)
    return true;  // not configured yet
  const auto mode = sensor_.mode();
  const bool ours = mode.supported && mode.width == kSensorWidth &&
                    mode.height == kSensorHeight &&
                    mode.format == emulators::camera::SensorFormat::yuv422;
  if (!ours) {
    if (now_us < sensor_.last_access_us() + kConfigGiveUpUs) return true;  // still setting up
    if (!mode.supported) return true;  // a fault the firmware itself must report
    error = "lgmd-detector configured the OV7670 for " + std::to_string(mode.width) + "x" +
            std::to_string(mode.height) + ", the camera port carries 160x120 YUV422";
    return false;
  }
  injector_.start(now_us);
  return true;
}

bool DetectorPeripherals::deliver_frame(const world::TrueState& state,
                                        rig::endpoint::FirmwareEndpoint& detector) {
  const uint64_t vsync_us = injector_.next_due_us();
  renderer_.render_into(rig::render::Pose{state.position_m, state.attitude}, image_);
  rendered_.push(image_);
  emulators::camera::SensorMode mode;
  if (injector_.render(pixels_, mode) != emulators::camera::InjectOutcome::frame) return false;
  detector.deliver_frame(shm_->write(pixels_.data(), pixels_.size(), vsync_us));
  ++frames_;
  return true;
}

}  // namespace rig::trial
