// A whole firmware process with its sensor bus on SocketCAN (vcan0) instead
// of the rig-internal bus: the same I2C round trip, and candump sees the
// tunnelled request and response frames. Label socketcan (run inside
// User-Mode Linux where the kernel has no vcan: scripts/in-uml.sh).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "hal/status.hpp"
#include "rig/process/firmware_process.hpp"
#include "test_sensor_server.hpp"

extern char** environ;

namespace rp = rig::process;
using rig::process::testing::SensorServer;

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

uint64_t wall_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000u + static_cast<uint64_t>(ts.tv_nsec) / 1000000u;
}

}  // namespace

TEST(SocketCanProcess, I2cOverVcan0IsServedAndCandumpSeesIt) {
  const std::string log_path = testing::TempDir() + "process-candump-" + std::to_string(getpid()) + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const char* argv[] = {"candump", "-L", "vcan0", nullptr};
  pid_t dump = -1;
  ASSERT_EQ(posix_spawnp(&dump, "candump", &actions, nullptr, const_cast<char**>(argv), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  rp::FirmwareSpec spec;
  spec.name = "echo-on-vcan0";
  spec.executable = ECHO_FIRMWARE;
  spec.usarts = {{1, 115200}, {3, 115200}};
  spec.cans = {{1, "vcan0"}};
  spec.node_id = 1;
  spec.extra_args = {"--i2c1=can1"};
  std::string error;
  auto fw = rp::FirmwareProcess::launch(spec, error);
  ASSERT_NE(fw, nullptr) << error;
  auto server = std::make_shared<SensorServer>();
  fw->set_bus_handler([server](uint8_t bus, uint64_t t, const protocols::CanFrame& in,
                               rp::BusReplies& out) { (*server)(bus, t, in, out); });

  // candump is up once it logs something; until then, ask again (bounded).
  std::vector<uint8_t> reply;
  uint64_t t = 0;
  const uint64_t deadline = wall_ms() + 10000;
  do {
    reply.clear();
    const uint8_t cmd = 'I';
    t += 5000;
    ASSERT_TRUE(fw->deliver_usart(3, &cmd, 1, t - 4500, 86805, error)) << error;
    for (uint64_t end = t - 3000; end <= t; end += 1000) {
      const rp::QuantumResult r = fw->run_until(end);
      ASSERT_TRUE(r.ok()) << r.message;
      reply.insert(reply.end(), r.tx[2].begin(), r.tx[2].end());
    }
    ASSERT_EQ(reply.size(), 10u);
    EXPECT_EQ(reply[0], static_cast<uint8_t>(hal::Status::ok));
    EXPECT_EQ(reply[1], 0x68);
  } while (read_file(log_path).find("#0111680001680000") == std::string::npos &&
           wall_ms() < deadline);
  kill(dump, SIGTERM);
  waitpid(dump, nullptr, 0);

  const std::string log = read_file(log_path);
  // Request header 01010N00: i2c_transfer on i2c1 to 0x68, tx 1 (0x75), rx 1.
  EXPECT_NE(log.find(" vcan0 0101"), std::string::npos) << log;
  EXPECT_NE(log.find("#0111680101750000"), std::string::npos) << log;
  // Response header 0201NN00: ack with the value 0x68.
  EXPECT_NE(log.find(" vcan0 0201"), std::string::npos) << log;
  EXPECT_NE(log.find("#0111680001680000"), std::string::npos) << log;
}
