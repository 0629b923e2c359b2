#pragma once
// The flight-controller board as the rig wires it: its peripherals
// (fc_peripherals.hpp) and how its firmware is started, both from the FC's
// own pin-out (fc/board_pinout.hpp): USART2 the detector link, USART3 the
// console, I2C1/SPI1/GPIO on sensor bus CAN1 (rig-internal, or SocketCAN).
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "fc/board_pinout.hpp"
#include "rig/board/board_endpoint.hpp"
#include "rig/board/i2c_target_devices.hpp"
#include "rig/endpoint/firmware_endpoint.hpp"
#include "rig/process/firmware_process.hpp"
#include "rig/scenario/scenario.hpp"
#include "rig/trial/fc_peripherals.hpp"

namespace rig::trial {

class FcBench {
 public:
  static constexpr uint8_t kDetectorUsart = fc::pinout::kDetectorUsart;
  static constexpr uint8_t kConsoleUsart = fc::pinout::kDebugUsart;
  static constexpr uint32_t kConsoleBaud = fc::pinout::kDebugBaud;
  static constexpr uint16_t kNodeId = 1;  // on the sensor bus

  FcBench(const scenario::Scenario& sc, std::ostream& candump, std::ostream& ground_station);

  FcPeripherals& io() { return io_; }
  // The host build's process: its USARTs at the scenario's bauds, its sensor
  // devices reached over CAN1.
  rig::process::FirmwareSpec firmware_spec(const std::string& executable, uint32_t reply_timeout_ms) const;
  // The board image in the STM32F407 emulator, with the MPU6050, PX4Flow
  // and SRF02 on its I2C1 (byte level, i2c_target_devices.hpp) and the
  // nRF24L01 on SPI1 behind its chip select, CE and IRQ on their GPIO pins
  // (spi_devices.hpp), as the port's pin-out wires them: its payloads reach
  // the ground station as a host FC's do. SPI1's second chip select is
  // declared with nothing behind it, so a word there is counted.
  // fc-firmware-hil.elf leaves those pins alone and reaches all four
  // devices over CAN1, through the sensor-bus server that the bus handler
  // serves.
  // own_thread: its quanta run in a thread of their own, beside the
  // detector's (BoardEndpointConfig::own_thread).
  // Throws std::runtime_error when the image cannot be loaded.
  std::unique_ptr<rig::board::BoardEndpoint> board_endpoint(const std::string& image_path, bool own_thread = true);
  // The scenario's mission, typed on the console at start as an operator
  // would (mission_console.hpp), at the console's baud, from first_us on.
  bool deliver_mission(rig::endpoint::FirmwareEndpoint& fc, std::string& error, uint64_t first_us = 0) const;
  // A board image enables its console receiver during boot (its boot line
  // is out at 210 ms); bytes before that are lost, as on the chip, so the
  // mission is typed after it.
  static constexpr uint64_t kBoardMissionAtUs = 300'000;
  // What the board FC's buses did that a host FC's would not show: SPI
  // transactions and the words nobody took, I2C transactions and answers
  // that differed from the committed transfer (verdict counters; empty for
  // a host FC).
  std::vector<std::pair<std::string, uint64_t>> board_counters() const;

 private:
  const scenario::Scenario& sc_;
  FcPeripherals io_;
  rig::board::I2cTargetDevices board_i2c_;
  const rig::board::BoardEndpoint* board_ = nullptr;
};

}  // namespace rig::trial
