// The host port's command line: every argument of docs/lockstep.md parses,
// and every bad one is named.
#include "hal/host/host_config.hpp"

#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "hal/host/can_link.hpp"
#include "hal/host/host_board.hpp"
#include "protocols/sensor_bus.hpp"

using hal::host::CanConfig;
using hal::host::parse_command_line;

TEST(HostCommandLine, EveryArgumentParses) {
  const auto r = parse_command_line({"--usart1=/dev/pts/3:9600", "--usart6=/tmp/x", "--can1=vcan0",
                                     "--can2=fd:11", "--i2c1=can2", "--spi3=can1", "--gpio=can1",
                                     "--i2c-hz=100000", "--spi-hz=1000000", "--bus-timeout-ms=50",
                                     "--rx-timeout-ms=70", "--camera-shm=/cam", "--lockstep-fd=10", "--rings-fd=9",
                                     "--speed=2.5", "--node-id=2", "--seed=12345678901"});
  ASSERT_TRUE(r.ok) << r.error;
  const auto& c = r.config;
  ASSERT_TRUE(c.usart[0]);
  EXPECT_EQ(c.usart[0]->path, "/dev/pts/3");
  EXPECT_EQ(c.usart[0]->baud, 9600u);
  ASSERT_TRUE(c.usart[5]);
  EXPECT_EQ(c.usart[5]->baud, 115200u);
  EXPECT_FALSE(c.usart[1]);
  EXPECT_EQ(c.can[0].kind, CanConfig::Kind::socketcan);
  EXPECT_EQ(c.can[0].interface, "vcan0");
  EXPECT_EQ(c.can[1].kind, CanConfig::Kind::fd);
  EXPECT_EQ(c.can[1].fd, 11);
  EXPECT_EQ(c.i2c_can[0], 2);
  EXPECT_EQ(c.spi_can[2], 1);
  EXPECT_EQ(c.gpio_can, 1);
  EXPECT_EQ(c.i2c_hz, 100000u);
  EXPECT_EQ(c.spi_hz, 1000000u);
  EXPECT_EQ(c.bus_timeout_ms, 50u);
  EXPECT_EQ(c.rx_timeout_ms, 70u);
  EXPECT_EQ(c.camera_shm, "/cam");
  EXPECT_EQ(c.lockstep_fd, 10);
  EXPECT_EQ(c.rings_fd, 9);
  EXPECT_NEAR(c.speed, 2.5, 1e-12);
  EXPECT_EQ(c.node_id, 2);
  EXPECT_EQ(c.seed, 12345678901u);
}

TEST(HostCommandLine, NoArgumentsIsAFreeRunningBoardWithNothingWired) {
  const auto r = parse_command_line({});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.config.lockstep_fd, -1);
  std::string error;
  auto board = hal::host::HostBoard::create(r.config, error);
  ASSERT_NE(board, nullptr) << error;
  EXPECT_EQ(board->usart(1), nullptr);
  EXPECT_EQ(board->i2c(1), nullptr);
  EXPECT_EQ(board->can(1), nullptr);
  EXPECT_EQ(board->camera(), nullptr);
  EXPECT_NE(board->gpio(), nullptr);
  EXPECT_NE(board->pwm(), nullptr);
  EXPECT_TRUE(board->running());
}

TEST(HostCommandLine, BadArgumentsAreNamed) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--usart7=/dev/null", "1..6"},
      {"--usart1=/dev/null:fast", "baud"},
      {"--usart1=:9600", "path"},
      {"--can3=vcan0", "1..2"},
      {"--can1=fd:x", "fd:N"},
      {"--can1=averyveryverylongname", "1..15"},
      {"--i2c1=can3", "can1 or can2"},
      {"--i2c4=can1", "1..3"},
      {"--speed=0", "> 0"},
      {"--node-id=70000", "0..65535"},
      {"--seed=-1", "unsigned"},
      {"--start-us=x", "0..2^52"},
      {"--start-us=5000", "needs --lockstep-fd"},
      {"--lockstep-fd=", "descriptor"},
      {"--rings-fd=x", "descriptor"},
      {"--camera-shm=/a/b", "'/'"},
      {"--pwm=can3", "can1 or can2"},
      {"--pwm=can1", "not configured"},
      {"--frobnicate", "unknown"},
      {"usart1=/dev/null", "unknown"},
  };
  for (const auto& [arg, why] : cases) {
    const auto r = parse_command_line({arg});
    EXPECT_FALSE(r.ok) << arg;
    EXPECT_NE(r.error.find("'" + arg + "'"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(why), std::string::npos) << arg << ": " << r.error;
  }
}

TEST(HostCommandLine, ABusOverAnUnconfiguredCanIsNamed) {
  const auto r = parse_command_line({"--i2c2=can1"});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("--i2c2=can1"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("--can1"), std::string::npos) << r.error;
}

TEST(HostCommandLine, AMissingPtyIsNamed) {
  const auto r = parse_command_line({"--usart2=/nonexistent/pty"});
  ASSERT_TRUE(r.ok);
  std::string error;
  EXPECT_EQ(hal::host::HostBoard::create(r.config, error), nullptr);
  EXPECT_NE(error.find("--usart2"), std::string::npos) << error;
  EXPECT_NE(error.find("/nonexistent/pty"), std::string::npos) << error;
}

TEST(HostCommandLine, AMissingCanInterfaceIsNamedOnAnyKernel) {
  const auto r = parse_command_line({"--can1=nosuchcan7"});
  ASSERT_TRUE(r.ok);
  std::string error;
  EXPECT_EQ(hal::host::HostBoard::create(r.config, error), nullptr);
  EXPECT_NE(error.find("--can1"), std::string::npos) << error;
  EXPECT_NE(error.find("'nosuchcan7'"), std::string::npos) << error;
  EXPECT_TRUE(error.find("does not exist") != std::string::npos ||
              error.find("no SocketCAN") != std::string::npos)
      << error;
}

TEST(HostCommandLine, RingsThatAreNotARingAreaAreNamed) {
  // A descriptor of the wrong size (an empty memfd) is refused, not mapped.
  const int fd = memfd_create("not-rings", MFD_CLOEXEC);
  ASSERT_GE(fd, 0);
  const auto r = parse_command_line({"--rings-fd=" + std::to_string(fd)});
  ASSERT_TRUE(r.ok) << r.error;
  std::string error;
  EXPECT_EQ(hal::host::HostBoard::create(r.config, error), nullptr);
  EXPECT_NE(error.find("--rings-fd=" + std::to_string(fd)), std::string::npos) << error;
  EXPECT_NE(error.find("ring area"), std::string::npos) << error;
  close(fd);
}

TEST(HostCommandLine, PwmOnCanIsFreeRunningOnly) {
  const auto free = parse_command_line({"--can1=fd:11", "--pwm=can1"});
  ASSERT_TRUE(free.ok) << free.error;
  EXPECT_EQ(free.config.pwm_can, 1);
  const auto r = parse_command_line({"--can1=fd:11", "--pwm=can1", "--lockstep-fd=10"});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("--pwm=can1"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("free-running only"), std::string::npos) << r.error;
}

TEST(HostCommandLine, FreeRunningPwmGoesOutAsMotorReportsAfterEachCompleteWrite) {
  int pair[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, pair), 0);
  const auto r = parse_command_line({"--can1=fd:" + std::to_string(pair[1]), "--pwm=can1", "--node-id=1"});
  ASSERT_TRUE(r.ok) << r.error;
  std::string error;
  auto board = hal::host::HostBoard::create(r.config, error);
  ASSERT_NE(board, nullptr) << error;
  auto rig = hal::host::open_fd_can(pair[0], error, true, nullptr, true);
  ASSERT_NE(rig, nullptr) << error;
  hal::PwmOut& pwm = *board->pwm();
  ASSERT_EQ(pwm.configure(400), hal::Status::ok);
  const auto write_all = [&](uint16_t a, uint16_t b, uint16_t c, uint16_t d) {
    pwm.set_pulse_us(0, a);
    pwm.set_pulse_us(1, b);
    pwm.set_pulse_us(2, c);
    pwm.set_pulse_us(3, d);
  };
  write_all(1100, 1000, 1500, 1000);  // a report
  write_all(1100, 1000, 1500, 1000);  // unchanged: none
  pwm.set_pulse_us(2, 1600);          // mid-update: none yet
  pwm.set_pulse_us(3, 1000);          // the update complete: a report
  pwm.set_pulse_us(5, 1200);          // past the report's four channels: none
  std::vector<protocols::MotorReport> got;
  hal::host::BusPacket p;
  while (rig->receive_packet(p, 200) == hal::host::LinkRecv::frame)
    for (size_t i = 0; i < p.count; ++i) {
      protocols::MotorReport m;
      ASSERT_TRUE(protocols::decode_motor_report(p.frames[i], m));
      got.push_back(m);
    }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].node, 1);
  EXPECT_EQ(got[0].sequence, 0);
  EXPECT_EQ(got[0].pulse_us[0], 1100);
  EXPECT_EQ(got[0].pulse_us[2], 1500);
  EXPECT_EQ(got[1].sequence, 1);
  EXPECT_EQ(got[1].pulse_us[0], 1100);
  EXPECT_EQ(got[1].pulse_us[2], 1600);
  EXPECT_EQ(got[1].pulse_us[3], 1000);
  board.reset();
  close(pair[1]);
}
