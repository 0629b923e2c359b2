#include "rig/trial/fc_bench.hpp"

#include "rig/trial/mission_console.hpp"

namespace rig::trial {

FcBench::FcBench(const scenario::Scenario& sc, std::ostream& candump, std::ostream& ground_station)
    : sc_(sc), io_(sc.seed, candump, ground_station) {}

rig::process::FirmwareSpec FcBench::firmware_spec(const std::string& executable,
                                                  uint32_t reply_timeout_ms) const {
  rig::process::FirmwareSpec s;
  s.name = "fc-firmware";
  s.executable = executable;
  s.usarts = {{kDetectorUsart, sc_.detector_link.baud}, {kConsoleUsart, kConsoleBaud}};
  const uint8_t bus = 1;
  s.cans = {{bus, sc_.sensor_bus == scenario::SensorBus::socketcan ? sc_.can_interface : ""}};
  s.node_id = kNodeId;
  s.seed = sc_.seed;
  const std::string on_bus = "=can" + std::to_string(bus);
  s.extra_args = {"--i2c" + std::to_string(fc::pinout::kSensorI2c) + on_bus,
                  "--spi" + std::to_string(fc::pinout::kRadioSpi) + on_bus, "--gpio" + on_bus};
  s.reply_timeout_ms = reply_timeout_ms;
  return s;
}

std::unique_ptr<rig::board::BoardEndpoint> FcBench::board_endpoint(const std::string& image_path) {
  auto fc = std::make_unique<rig::board::BoardEndpoint>(rig::board::BoardEndpointConfig{"fc-firmware", image_path, {}});
  board_i2c_.attach(io_.imu());
  board_i2c_.attach(io_.flow());
  board_i2c_.attach(io_.ranger());
  fc->attach_i2c(fc::pinout::kSensorI2c, &board_i2c_);
  return fc;
}

bool FcBench::deliver_mission(rig::endpoint::FirmwareEndpoint& fc, std::string& error, uint64_t first_us) const {
  const std::string lines = mission_console_lines(sc_);
  const uint32_t byte_ns = 10'000'000'000u / kConsoleBaud;  // 10 bits a character (8N1)
  return fc.deliver_usart(kConsoleUsart, reinterpret_cast<const uint8_t*>(lines.data()), lines.size(),
                          first_us + 1 + byte_ns / 1000, byte_ns, error);
}

}  // namespace rig::trial
