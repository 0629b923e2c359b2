#pragma once
// Everything the detector board's camera connector reaches, as the rig wires
// it: the OV7670 emulator on I2C2 (SCCB) behind a sensor-bus server, the
// camera's frames rendered from the Bullet world at the detector camera's
// pose, put on the sensor by the stimulus injector and written into the
// camera shared memory that the firmware's DCMI port reads.
//
// The frame schedule starts once the firmware has reset and configured the
// sensor (1 ms without SCCB traffic), as on the board: a frame's VSYNC falls
// every frame period of the mode the firmware chose.
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "detector/ov7670_setup.hpp"
#include "emulators/camera/frame_source.hpp"
#include "emulators/camera/ov7670.hpp"
#include "emulators/camera/stimulus_injector.hpp"
#include "rig/process/camera_writer.hpp"
#include "rig/process/firmware_process.hpp"
#include "rig/render/renderer.hpp"
#include "rig/sensor_bus/candump_writer.hpp"
#include "rig/sensor_bus/sensor_bus_server.hpp"
#include "rig/world/world.hpp"
#include "rig/scenario/scenario.hpp"
#include "rig/trial/camera_fault_injector.hpp"
#include "rig/trial/detector_camera_port.hpp"

namespace rig::trial {

class DetectorPeripherals {
 public:
  // The camera mode the detector firmware configures (its OV7670 set-up)
  // and the shm carries.
  static constexpr uint16_t kSensorWidth = detector::kCameraWidth;
  static constexpr uint16_t kSensorHeight = detector::kCameraHeight;

  // Throws std::runtime_error when the camera shared memory cannot be made.
  DetectorPeripherals(const scenario::CameraSpec& camera, const world::World& world,
                      std::ostream& candump, const std::string& shm_name);

  rig::endpoint::BusHandler bus_handler() { return port_.bus_handler(); }
  const std::string& shm_name() const { return port_.shm_name(); }
  // Once the detector has mapped the camera (it said Hello): nothing left to leak.
  void unlink_shm() { port_.unlink_shm(); }

  // Starts the frame schedule once the sensor is configured; false with
  // `error` if the firmware chose a mode the camera port does not carry, or
  // one whose frame period is too short for camera.faults.vsync_jitter_us.
  bool poll_configuration(uint64_t now_us, std::string& error);
  bool streaming() const { return port_.injector().started(); }
  // VSYNC time of the next frame (streaming only): the sensor's nominal
  // schedule moved by camera.faults.vsync_jitter_us, when set.
  uint64_t next_frame_us() const;
  // Renders the frame due at next_frame_us() from `state` and hands it to the
  // firmware's camera port. False when the sensor delivered nothing (a fault).
  // detector nullptr: published in the shm as its latest frame only (a
  // free-running detector reads that).
  bool deliver_frame(const world::TrueState& state, rig::endpoint::FirmwareEndpoint* detector);
  bool deliver_frame(const world::TrueState& state, rig::endpoint::FirmwareEndpoint& detector) {
    return deliver_frame(state, &detector);
  }

  uint32_t frames_delivered() const { return port_.frames_delivered(); }
  // The scenario's camera faults (camera.faults), applied to every frame
  // rendered from now on; a dropped frame moves the schedule on but never
  // reaches the firmware (frames_delivered() does not count it).
  void inject_faults(const scenario::CameraFaults& faults, uint64_t seed) { faults_.emplace(faults, seed); }
  const std::optional<CameraFaultInjector>& faults() const { return faults_; }
  const rig::sensor_bus::SensorBusServer& server() const { return port_.server(); }
  // The detector started again (a reboot): see DetectorCameraPort.
  void firmware_restarted() { port_.firmware_restarted(); }
  // The OV7670 itself, for a board image's byte-level SCCB (I2C2).
  emulators::camera::Ov7670& sensor() { return port_.sensor(); }
  const cv::Mat& last_image() const { return image_; }

 private:
  emulators::camera::PushedFrameSource rendered_{"rig/render"};
  rig::render::Renderer renderer_;
  rig::sensor_bus::CandumpWriter candump_;
  DetectorCameraPort port_;
  cv::Mat image_;
  std::optional<CameraFaultInjector> faults_;
  int64_t vsync_offset_us() const;
};

}  // namespace rig::trial
