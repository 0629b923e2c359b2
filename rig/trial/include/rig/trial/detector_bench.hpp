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
#include "rig/process/firmware_process.hpp"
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

  // The detector's host process on any camera shm: the trial's and the
  // open-loop tool's (tools/openloop) one spec.
  static rig::process::FirmwareSpec host_firmware_spec(const std::string& executable, const std::string& camera_shm,
                                                       uint32_t link_baud, uint64_t seed, uint32_t reply_timeout_ms);

 private:
  const scenario::Scenario& sc_;
  DetectorPeripherals io_;
};

}  // namespace rig::trial
