#include "rig/trial/detector_bench.hpp"

#include <stdexcept>

#include "detector/detector_stats.hpp"

namespace rig::trial {

DetectorBench::DetectorBench(const scenario::Scenario& sc, const world::World& world, std::ostream& candump,
                             const std::string& shm_name)
    : sc_(sc), io_(sc.camera, world, candump, shm_name) {}

std::unique_ptr<rig::board::BoardEndpoint> DetectorBench::board_endpoint(const std::string& image_path,
                                                                         emulators::camera::Ov7670& sensor,
                                                                         const std::string& camera_shm,
                                                                         rig::board::I2cTargetDevices& sccb,
                                                                         emulators::stm32f4::MachineConfig machine) {
  auto det = std::make_unique<rig::board::BoardEndpoint>(
      rig::board::BoardEndpointConfig{"lgmd-detector", image_path, std::move(machine)});
  sccb.attach(sensor);
  det->attach_i2c(detector::pinout::kSccbI2c, &sccb);
  std::string error;
  auto feed = rig::board::DcmiCameraFeed::open(
      camera_shm,
      [&sensor] {
        return uint64_t{sensor.mode().frame_period_us} * 1'000'000ull * kReadoutLines / kFrameLines;
      },
      error);
  if (!feed) throw std::runtime_error("lgmd-detector (board): " + error);
  det->attach_camera(std::move(feed));
  return det;
}

BoardComputeCycles read_compute_cycles(const rig::board::BoardEndpoint& det) {
  namespace layout = detector::stats_layout;
  BoardComputeCycles c;
  const auto& symbols = det.image().symbols;
  const auto at = symbols.find("lgmd_detector_stats");
  if (at == symbols.end()) {
    c.why_not = det.image_path() + " has no symbol lgmd_detector_stats";
    return c;
  }
  if (!det.alive()) {
    c.why_not = "the board is not running at the end (powered off or stopped): its RAM is not read";
    return c;
  }
  const auto& machine = det.machine();
  uint32_t stats = 0;
  if (!machine.read_memory(at->second, &stats, 4) || stats == 0) {
    c.why_not = "lgmd_detector_stats is not set (the detector never started)";
    return c;
  }
  uint8_t bytes[layout::kBytes];
  if (!machine.read_memory(stats, bytes, sizeof bytes)) {
    c.why_not = "lgmd_detector_stats points outside RAM";
    return c;
  }
  auto u32 = [&](uint32_t off) {
    return uint32_t{bytes[off]} | uint32_t{bytes[off + 1]} << 8 | uint32_t{bytes[off + 2]} << 16 |
           uint32_t{bytes[off + 3]} << 24;
  };
  c.read = true;
  c.frames_processed = u32(layout::kFramesProcessed);
  c.last = u32(layout::kLastComputeCycles);
  c.max = u32(layout::kMaxComputeCycles);
  c.total = uint64_t{u32(layout::kTotalComputeCycles)} | uint64_t{u32(layout::kTotalComputeCycles + 4)} << 32;
  return c;
}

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
