#pragma once
// The detector board's camera connector as the rig wires it, whatever the
// pictures come from: the OV7670 emulator on the detector's SCCB bus behind
// a sensor-bus server, the stimulus injector that puts a frame source's
// images on the sensor at the VSYNC times of the mode the firmware chose,
// and the camera shared memory the firmware's DCMI port reads. Trials feed
// it frames rendered from the world (detector_peripherals.hpp); lgmd-openloop
// feeds it a video.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "emulators/camera/frame_source.hpp"
#include "emulators/camera/ov7670.hpp"
#include "emulators/camera/stimulus_injector.hpp"
#include "rig/endpoint/firmware_endpoint.hpp"
#include "rig/process/camera_writer.hpp"
#include "rig/sensor_bus/candump_writer.hpp"
#include "rig/sensor_bus/sensor_bus_server.hpp"
#include "rig/trial/bus_bridge.hpp"

namespace rig::trial {

class DetectorCameraPort {
 public:
  // Throws std::runtime_error when the camera shared memory cannot be made,
  // std::invalid_argument for bad injector options. candump may be null.
  DetectorCameraPort(emulators::camera::FrameSource& source, emulators::camera::InjectorOptions options,
                     const std::string& shm_name, rig::sensor_bus::CandumpWriter* candump);

  rig::endpoint::BusHandler bus_handler() { return bridge_.handler(); }
  const std::string& shm_name() const { return shm_->name(); }
  // Once the firmware has mapped the camera (it said Hello): nothing left to leak.
  void unlink_shm() { shm_->unlink_name(); }
  emulators::camera::Ov7670& sensor() { return sensor_; }
  const emulators::camera::Ov7670& sensor() const { return sensor_; }
  emulators::camera::StimulusInjector& injector() { return injector_; }
  const emulators::camera::StimulusInjector& injector() const { return injector_; }
  const rig::sensor_bus::SensorBusServer& server() const { return server_; }
  // The detector started again: its sensor-bus transactions start over.
  void firmware_restarted() { server_.reset_node(protocols::sensor_node::detector); }

  // Puts the frame due at injector().next_due_us() on the sensor and, when
  // the sensor streamed one, hands it to the firmware's camera port stamped
  // with that VSYNC time moved by vsync_offset_us (a VSYNC jitter fault).
  // detector nullptr: the frame is only published in the shm as its latest
  // (a free-running firmware's camera port reads that).
  emulators::camera::InjectOutcome deliver_next(rig::endpoint::FirmwareEndpoint* detector,
                                                emulators::camera::SensorMode& mode, int64_t vsync_offset_us = 0);
  emulators::camera::InjectOutcome deliver_next(rig::endpoint::FirmwareEndpoint& detector,
                                                emulators::camera::SensorMode& mode, int64_t vsync_offset_us = 0) {
    return deliver_next(&detector, mode, vsync_offset_us);
  }
  uint32_t frames_delivered() const { return frames_; }

 private:
  emulators::camera::Ov7670 sensor_;
  emulators::camera::StimulusInjector injector_;
  BusBridge bridge_;
  rig::sensor_bus::SensorBusServer server_;
  std::unique_ptr<rig::process::CameraWriter> shm_;
  std::vector<uint8_t> pixels_;
  uint32_t frames_ = 0;
};

}  // namespace rig::trial
