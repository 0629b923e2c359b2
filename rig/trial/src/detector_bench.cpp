#include "rig/trial/detector_bench.hpp"

namespace rig::trial {

DetectorBench::DetectorBench(const scenario::Scenario& sc, const world::World& world, std::ostream& candump,
                             const std::string& shm_name)
    : sc_(sc), io_(sc.camera, world, candump, shm_name) {}

rig::process::FirmwareSpec DetectorBench::host_firmware_spec(const std::string& executable,
                                                             const std::string& camera_shm, uint32_t link_baud,
                                                             uint64_t seed, uint32_t reply_timeout_ms) {
  rig::process::FirmwareSpec s;
  s.name = "lgmd-detector";
  s.executable = executable;
  s.usarts = {{kLinkUsart, link_baud}};
  const uint8_t bus = 1;
  s.cans = {{bus, ""}};
  s.camera_shm = camera_shm;
  s.node_id = kNodeId;
  s.seed = seed;
  s.extra_args = {"--i2c" + std::to_string(detector::pinout::kSccbI2c) + "=can" + std::to_string(bus)};
  s.reply_timeout_ms = reply_timeout_ms;
  return s;
}

}  // namespace rig::trial
