#pragma once
// The detector board as the rig wires it: its peripherals (the OV7670 on
// SCCB, the rendered camera, detector_peripherals.hpp) and how its firmware
// is started, from the detector's pin-out (detector/board_pinout.hpp):
// USART1 the result link, I2C2 (SCCB) on sensor bus CAN1, the camera shm.
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

#include "detector/board_pinout.hpp"
#include "rig/board/board_endpoint.hpp"
#include "rig/board/i2c_target_devices.hpp"
#include "rig/process/firmware_process.hpp"
#include "rig/trial/board_compute_cycles.hpp"
#include "rig/scenario/scenario.hpp"
#include "rig/trial/detector_peripherals.hpp"
#include "rig/world/world.hpp"

namespace rig::trial {

class DetectorBench {
 public:
  static constexpr uint8_t kLinkUsart = detector::pinout::kLinkUsart;
  static constexpr uint16_t kNodeId = 2;  // on the sensor bus

  // Throws std::runtime_error when the camera shared memory cannot be made.
  DetectorBench(const scenario::Scenario& sc, const world::World& world, std::ostream& candump,
                const std::string& shm_name);

  DetectorPeripherals& io() { return io_; }
  rig::process::FirmwareSpec firmware_spec(const std::string& executable, uint32_t reply_timeout_ms) const {
    return host_firmware_spec(executable, io_.shm_name(), sc_.detector_link.baud, sc_.seed, reply_timeout_ms);
  }

  // The board image in the STM32F407 emulator: the OV7670 on I2C2 (SCCB)
  // through the byte-level adapter, the camera shm's frames into its DCMI,
  // each read out over the sensor mode's active lines (kReadoutLines of
  // kFrameLines of the frame period: the OV7670's VGA timing, which QQVGA
  // keeps). Throws std::runtime_error naming the image or the shm and why.
  std::unique_ptr<rig::board::BoardEndpoint> board_endpoint(const std::string& image_path) {
    return board_endpoint(image_path, io_.sensor(), io_.shm_name(), board_i2c_);
  }
  // The same wiring on any OV7670 and camera shm (lgmd-openloop's): `sccb`
  // carries the sensor to the image's I2C2 and must outlive the endpoint;
  // `machine` configures the emulator (lgmd-openloop --profile).
  static std::unique_ptr<rig::board::BoardEndpoint> board_endpoint(const std::string& image_path,
                                                                   emulators::camera::Ov7670& sensor,
                                                                   const std::string& camera_shm,
                                                                   rig::board::I2cTargetDevices& sccb,
                                                                   emulators::stm32f4::MachineConfig machine = {});
  static constexpr uint32_t kReadoutLines = 480;
  static constexpr uint32_t kFrameLines = 510;
  const rig::board::I2cTargetDevices& board_sccb() const { return board_i2c_; }

  // The detector's host process on any camera shm: the trial's and the
  // open-loop tool's (tools/openloop) one spec.
  static rig::process::FirmwareSpec host_firmware_spec(const std::string& executable, const std::string& camera_shm,
                                                       uint32_t link_baud, uint64_t seed, uint32_t reply_timeout_ms);

 private:
  const scenario::Scenario& sc_;
  DetectorPeripherals io_;
  rig::board::I2cTargetDevices board_i2c_;
};

// The C-LGMD's compute cycles of a board detector image at the present.
BoardComputeCycles read_compute_cycles(const rig::board::BoardEndpoint& detector);

}  // namespace rig::trial
