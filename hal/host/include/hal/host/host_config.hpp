#pragma once
// What a host firmware process was told on its command line
// (docs/lockstep.md lists the arguments). Parsing is pure so that it is
// tested without starting anything.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hal::host {

struct UsartConfig {
  std::string path;       // PTY slave or tty device
  uint32_t baud = 115200;
};

struct CanConfig {
  enum class Kind : uint8_t { none, socketcan, fd };
  Kind kind = Kind::none;
  std::string interface;  // socketcan: interface name
  int fd = -1;            // fd: inherited SOCK_SEQPACKET socket of can records
};

struct HostConfig {
  std::array<std::optional<UsartConfig>, 6> usart;  // index 0 = USART1
  std::array<CanConfig, 2> can;                     // index 0 = CAN1
  std::array<uint8_t, 3> i2c_can{};   // I2Cn -> CAN bus number (1..2), 0 = not wired
  std::array<uint8_t, 3> spi_can{};
  uint8_t gpio_can = 0;
  // Free-running only: channels 0..3 are sent as a motor report
  // (protocols/sensor_bus.hpp) on this CAN bus (1..2) after each complete
  // write that changed them; 0: not sent (in lockstep the changes travel in
  // Done).
  uint8_t pwm_can = 0;
  uint32_t i2c_hz = 400000;
  uint32_t spi_hz = 8000000;
  uint32_t bus_timeout_ms = 2000;
  uint32_t rx_timeout_ms = 5000;
  std::string camera_shm;
  int lockstep_fd = -1;               // -1: free-running real-time mode
  int rings_fd = -1;                  // inherited RingArea (channel.hpp), or -1: plain packets
  double speed = 1.0;                 // free-running: simulated s per wall s
  uint16_t node_id = 0;
  uint64_t seed = 0;
  // Lockstep: the simulated time the clock starts at (a firmware restarted
  // in the middle of a trial, where the rig's time already is).
  uint64_t start_us = 0;
};

struct ParseResult {
  bool ok = false;
  std::string error;   // names the offending argument
  HostConfig config;
};

ParseResult parse_command_line(const std::vector<std::string_view>& args);

}  // namespace hal::host
