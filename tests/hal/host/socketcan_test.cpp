// The host port's CAN on a real SocketCAN interface (vcan0). Needs a kernel
// with vcan: run directly there, or inside User-Mode Linux with
// scripts/in-uml.sh (label socketcan; .ci/steps/30-socketcan.sh).
#include <fcntl.h>
#include <linux/can.h>
#include <net/if.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hal/host/host_board.hpp"
#include "protocols/candump_log.hpp"

extern char** environ;

namespace {

constexpr const char* kIface = "vcan0";

uint64_t wall_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000u + static_cast<uint64_t>(ts.tv_nsec) / 1000000u;
}

// A plain raw socket on vcan0: the "second socket" that watches the HAL.
class RawSocket {
 public:
  RawSocket() {
    fd_ = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd_ < 0) return;
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, kIface, IFNAMSIZ - 1);
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    if (ioctl(fd_, SIOCGIFINDEX, &ifr) == 0) addr.can_ifindex = ifr.ifr_ifindex;
    if (addr.can_ifindex == 0 || bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      close(fd_);
      fd_ = -1;
    }
  }
  ~RawSocket() {
    if (fd_ >= 0) close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  bool receive(can_frame& out, int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    return poll(&p, 1, timeout_ms) > 0 && read(fd_, &out, sizeof out) == sizeof out;
  }
  bool send(const can_frame& f) { return write(fd_, &f, sizeof f) == sizeof f; }

 private:
  int fd_ = -1;
};

std::unique_ptr<hal::host::HostBoard> board_on_vcan0() {
  const auto parsed = hal::host::parse_command_line({"--can1=vcan0"});
  std::string error;
  auto board = hal::host::HostBoard::create(parsed.config, error);
  EXPECT_NE(board, nullptr) << error << " (run under scripts/in-uml.sh on a kernel without vcan)";
  return board;
}

// Standard and extended ids, data and remote frames, every length 0..8.
std::vector<protocols::CanFrame> every_kind_of_frame() {
  std::vector<protocols::CanFrame> frames;
  for (int ext = 0; ext < 2; ++ext) {
    for (uint8_t len = 0; len <= 8; ++len) {
      protocols::CanFrame f;
      f.extended = ext == 1;
      f.id = f.extended ? 0x1ABCDE00u + len : 0x700u + len;
      f.dlc = len;
      for (uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<uint8_t>(0xA0 + 16 * i + len);
      frames.push_back(f);
    }
  }
  protocols::CanFrame rtr;
  rtr.id = 0x7FF;  // the highest standard id
  rtr.remote = true;
  rtr.dlc = 4;
  frames.push_back(rtr);
  protocols::CanFrame top;
  top.id = 0x1FFFFFFF;  // the highest extended id
  top.extended = true;
  top.dlc = 1;
  top.data[0] = 0xFF;
  frames.push_back(top);
  return frames;
}

pid_t spawn(const std::vector<std::string>& args, const std::string& out_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!out_path.empty())
    posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int run(const std::vector<std::string>& args) {
  const pid_t pid = spawn(args, "");
  if (pid < 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(SocketCan, FramesFromTheHalArriveIntactAtASecondSocket) {
  RawSocket watcher;
  ASSERT_TRUE(watcher.ok()) << "no vcan0: run under scripts/in-uml.sh";
  auto board = board_on_vcan0();
  ASSERT_NE(board, nullptr);
  hal::CanBus* can = board->can(1);
  ASSERT_NE(can, nullptr);
  for (const protocols::CanFrame& f : every_kind_of_frame()) {
    ASSERT_EQ(can->send(f), hal::Status::ok);
    can_frame raw{};
    ASSERT_TRUE(watcher.receive(raw, 2000)) << "frame id " << f.id << " never arrived";
    const uint32_t want_id = (f.extended ? (f.id | CAN_EFF_FLAG) : f.id) | (f.remote ? CAN_RTR_FLAG : 0);
    EXPECT_EQ(raw.can_id, want_id);
    EXPECT_EQ(raw.len, f.dlc);
    if (!f.remote) {
      for (uint8_t i = 0; i < f.dlc; ++i) EXPECT_EQ(raw.data[i], f.data[i]) << "byte " << int(i);
    }
  }
  EXPECT_EQ(can->stats().tx_frames, every_kind_of_frame().size());
}

TEST(SocketCan, CandumpRecordsWhatTheHalSent) {
  auto board = board_on_vcan0();
  ASSERT_NE(board, nullptr);
  hal::CanBus* can = board->can(1);
  const std::string log_path = testing::TempDir() + "candump-" + std::to_string(getpid()) + ".log";
  const pid_t dump = spawn({CANDUMP_EXECUTABLE, "-L", kIface}, log_path);
  ASSERT_GT(dump, 0) << "cannot start candump (can-utils)";
  // candump is ready once it has logged a probe frame (bounded wait).
  protocols::CanFrame probe;
  probe.id = 0x001;
  probe.dlc = 1;
  const uint64_t deadline = wall_ms() + 10000;
  while (read_file(log_path).find(" 001#") == std::string::npos && wall_ms() < deadline) {
    can->send(probe);
    timespec ts{0, 20000000};
    nanosleep(&ts, nullptr);
  }
  ASSERT_NE(read_file(log_path).find(" 001#"), std::string::npos) << "candump never logged";
  const auto frames = every_kind_of_frame();
  for (const auto& f : frames) ASSERT_EQ(can->send(f), hal::Status::ok);
  protocols::CanFrame end;
  end.id = 0x002;
  end.dlc = 0;
  can->send(end);
  while (read_file(log_path).find(" 002#") == std::string::npos && wall_ms() < deadline) {
    timespec ts{0, 10000000};
    nanosleep(&ts, nullptr);
  }
  kill(dump, SIGTERM);
  waitpid(dump, nullptr, 0);

  std::vector<protocols::CanFrame> logged;
  std::istringstream lines(read_file(log_path));
  std::string line;
  while (std::getline(lines, line)) {
    protocols::CandumpRecord rec;
    const auto p = protocols::parse_candump_line(line.data(), line.size(), rec);
    ASSERT_EQ(p.error, protocols::CandumpError::ok) << "line '" << line << "' at " << p.offset;
    EXPECT_STREQ(rec.iface, kIface);
    if (rec.frame.id == 0x001 || rec.frame.id == 0x002) continue;  // probes and end marker
    logged.push_back(rec.frame);
  }
  ASSERT_EQ(logged.size(), frames.size());
  for (size_t i = 0; i < frames.size(); ++i) EXPECT_TRUE(logged[i] == frames[i]) << "frame " << i;
}

TEST(SocketCan, FramesFromCansendReachTheHal) {
  auto board = board_on_vcan0();
  ASSERT_NE(board, nullptr);
  hal::CanBus* can = board->can(1);
  const std::vector<std::pair<std::string, protocols::CanFrame>> sent = {
      {"123#DEADBEEF", {0x123, false, false, 4, {0xDE, 0xAD, 0xBE, 0xEF}}},
      {"1ABCDEF0#0102030405060708", {0x1ABCDEF0, true, false, 8, {1, 2, 3, 4, 5, 6, 7, 8}}},
      {"7FF#", {0x7FF, false, false, 0, {}}},
      {"321#R", {0x321, false, true, 0, {}}},
  };
  for (const auto& [text, want] : sent) {
    ASSERT_EQ(run({CANSEND_EXECUTABLE, kIface, text}), 0) << "cansend " << text;
    protocols::CanFrame got;
    bool received = false;
    const uint64_t deadline = wall_ms() + 5000;
    while (!(received = can->receive(got)) && wall_ms() < deadline) {
      timespec ts{0, 1000000};
      nanosleep(&ts, nullptr);
    }
    ASSERT_TRUE(received) << text << " never reached the HAL";
    EXPECT_TRUE(got == want) << text << ": got id " << std::hex << got.id << " dlc " << int(got.dlc);
  }
}

TEST(SocketCan, AMissingInterfaceIsAClearError) {
  const auto parsed = hal::host::parse_command_line({"--can2=vcan9"});
  ASSERT_TRUE(parsed.ok);
  std::string error;
  EXPECT_EQ(hal::host::HostBoard::create(parsed.config, error), nullptr);
  EXPECT_NE(error.find("--can2"), std::string::npos) << error;
  EXPECT_NE(error.find("'vcan9' does not exist"), std::string::npos) << error;
}
