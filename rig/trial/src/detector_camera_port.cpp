#include "rig/trial/detector_camera_port.hpp"

#include <stdexcept>

#include "detector/board_pinout.hpp"
#include "detector/ov7670_setup.hpp"

namespace rig::trial {

namespace {

constexpr uint16_t kShmSlots = 4;
// The sensor-bus id the OV7670 is served on is the detector's SCCB bus.
static_assert(detector::pinout::kSccbI2c == 2, "SCCB is served on SensorBusId::i2c2");

std::unique_ptr<rig::process::CameraWriter> make_shm(const std::string& name) {
  protocols::camera_shm::Layout layout;
  if (!protocols::camera_shm::make_layout(0 /* yuv422 */, detector::kCameraWidth, detector::kCameraHeight,
                                          kShmSlots, layout))
    throw std::runtime_error("camera shared memory: bad layout");
  std::string error;
  auto shm = rig::process::CameraWriter::create(name, layout, error);
  if (!shm) throw std::runtime_error(error);  // names the object already
  return shm;
}

}  // namespace

DetectorCameraPort::DetectorCameraPort(emulators::camera::FrameSource& source,
                                       emulators::camera::InjectorOptions options, const std::string& shm_name,
                                       rig::sensor_bus::CandumpWriter* candump)
    : injector_(source, sensor_, options), server_(bridge_, candump), shm_(make_shm(shm_name)) {
  bridge_.attach(server_);
  server_.i2c_bus(protocols::SensorBusId::i2c2).attach(sensor_);
}

emulators::camera::InjectOutcome DetectorCameraPort::deliver_next(rig::endpoint::FirmwareEndpoint* detector,
                                                                  emulators::camera::SensorMode& mode,
                                                                  int64_t vsync_offset_us) {
  const auto vsync_us = static_cast<uint64_t>(static_cast<int64_t>(injector_.next_due_us()) + vsync_offset_us);
  const emulators::camera::InjectOutcome got = injector_.render(pixels_, mode);
  if (got != emulators::camera::InjectOutcome::frame) return got;
  const auto event = shm_->write(pixels_.data(), pixels_.size(), vsync_us);  // also published as latest
  if (detector != nullptr) detector->deliver_frame(event);
  ++frames_;
  return got;
}

}  // namespace rig::trial
