#include "rig/trial/fc_bench.hpp"

#include "hal/stm32f4/board_config.hpp"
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

std::unique_ptr<rig::board::BoardEndpoint> FcBench::board_endpoint(const std::string& image_path, bool own_thread) {
  // The Lockstep grants the FC first, so a worker thread of its own runs the
  // FC's quantum while the rig's thread runs the detector's.
  rig::board::BoardEndpointConfig fc_config{"fc-firmware", image_path, {}};
  fc_config.own_thread = own_thread;
  auto fc = std::make_unique<rig::board::BoardEndpoint>(std::move(fc_config));
  board_i2c_.attach(io_.imu());
  board_i2c_.attach(io_.flow());
  board_i2c_.attach(io_.ranger());
  fc->attach_i2c(fc::pinout::kSensorI2c, &board_i2c_);
  namespace config = hal::stm32f4::config;
  const config::SpiPins& spi = config::kSpi[fc::pinout::kRadioSpi - 1];
  auto ref = [](config::PinId p) { return rig::board::GpioPinRef{p.port, p.pin}; };
  auto gpio = [&](hal::Pin p) { return ref(config::kGpio[static_cast<size_t>(p)].id); };
  // nRF24L01 PS 8.3.1: SPI mode 0 (CPOL 0, CPHA 0), MSB first, 8-bit words.
  fc->spi().attach_spi(fc::pinout::kRadioSpi, ref(spi.cs[fc::pinout::kRadioCs]), &io_.radio(), "nRF24L01");
  for (uint8_t cs = 0; cs < spi.cs_count; ++cs)
    if (cs != fc::pinout::kRadioCs) fc->spi().attach_spi(fc::pinout::kRadioSpi, ref(spi.cs[cs]), nullptr, "no device");
  fc->spi().wire_output(gpio(fc::pinout::kRadioCe), &io_.radio(), emulators::nrf24l01::kPinCe);
  fc->spi().wire_input(gpio(fc::pinout::kRadioIrq), &io_.radio(), emulators::nrf24l01::kPinIrq);
  board_ = fc.get();
  return fc;
}

std::vector<std::pair<std::string, uint64_t>> FcBench::board_counters() const {
  if (board_ == nullptr) return {};
  return {
      {"fc_board_spi_transactions", board_->spi().transactions()},
      {"fc_board_spi_words", board_->spi().words_served()},
      {"fc_board_spi_words_unserved", board_->spi().words_unserved()},
      {"fc_board_i2c_transactions", board_i2c_.transactions()},
      {"fc_board_i2c_mismatches", board_i2c_.mismatches()},
      {"fc_board_system_resets", board_->system_resets()},
  };
}

bool FcBench::deliver_mission(rig::endpoint::FirmwareEndpoint& fc, std::string& error, uint64_t first_us) const {
  const std::string lines = mission_console_lines(sc_);
  const uint32_t byte_ns = 10'000'000'000u / kConsoleBaud;  // 10 bits a character (8N1)
  return fc.deliver_usart(kConsoleUsart, reinterpret_cast<const uint8_t*>(lines.data()), lines.size(),
                          first_us + 1 + byte_ns / 1000, byte_ns, error);
}

}  // namespace rig::trial
