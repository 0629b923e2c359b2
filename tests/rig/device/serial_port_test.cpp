// SerialPort against PTY pairs: the master stands for the board, the slave
// (what a board's /dev/ttyUSB0 would be) is what the port opens.
#include "rig/device/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace rig::device {
namespace {

struct Pty {
  int master = -1;
  std::string slave_path;
  Pty() {
    int slave = -1;
    char name[128] = {};
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) return;
    slave_path = name;
    ::close(slave);  // the port under test opens the slave by path, as a user would
  }
  ~Pty() { close_master(); }
  void close_master() {
    if (master >= 0) ::close(master);
    master = -1;
  }
};

std::vector<uint8_t> read_for(SerialPort& port, size_t want, int timeout_ms) {
  std::vector<uint8_t> got;
  uint8_t buf[256];
  for (int i = 0; i < 50 && got.size() < want; ++i) {
    const auto r = port.read(buf, sizeof buf, timeout_ms / 50 + 1);
    if (r.status == ReadStatus::data) got.insert(got.end(), buf, buf + r.bytes);
    if (r.status == ReadStatus::hung_up || r.status == ReadStatus::error) break;
  }
  return got;
}

std::filesystem::path temp_path(const char* stem) {
  return std::filesystem::temp_directory_path() / (std::string(stem) + "-" + std::to_string(::getpid()));
}

TEST(SerialPort, OpensAPtySlaveRaw8N1WithoutFlowControl) {
  Pty pty;
  ASSERT_GE(pty.master, 0);
  std::string error;
  auto port = SerialPort::open(pty.slave_path, 115200, error);
  ASSERT_TRUE(port) << error;
  termios t{};
  ASSERT_EQ(tcgetattr(port->fd(), &t), 0);
  EXPECT_EQ(t.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_EQ(t.c_cflag & (PARENB | CSTOPB | CRTSCTS), 0u);
  EXPECT_NE(t.c_cflag & CLOCAL, 0u);
  EXPECT_NE(t.c_cflag & CREAD, 0u);
  EXPECT_EQ(t.c_iflag & (IXON | IXOFF | ICRNL | ISTRIP), 0u);
  EXPECT_EQ(t.c_lflag & (ICANON | ECHO | ISIG), 0u);
  EXPECT_EQ(t.c_oflag & OPOST, 0u);
  EXPECT_EQ(t.c_cc[VMIN], 0);
  EXPECT_EQ(t.c_cc[VTIME], 0);
  EXPECT_EQ(cfgetispeed(&t), static_cast<speed_t>(B115200));
  EXPECT_EQ(cfgetospeed(&t), static_cast<speed_t>(B115200));
  EXPECT_NE(::fcntl(port->fd(), F_GETFD) & FD_CLOEXEC, 0);
  EXPECT_EQ(port->kind(), PortKind::tty);
}

TEST(SerialPort, EveryByteValuePassesUnchangedBothWays) {
  Pty pty;
  ASSERT_GE(pty.master, 0);
  std::string error;
  auto port = SerialPort::open(pty.slave_path, 921600, error);
  ASSERT_TRUE(port) << error;
  std::vector<uint8_t> all(256);
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<uint8_t>(i);  // \r, \n, ^C, ^S, 0xff ...
  ASSERT_EQ(::write(pty.master, all.data(), all.size()), 256);
  EXPECT_EQ(read_for(*port, 256, 2000), all);
  ASSERT_TRUE(port->write_all(all.data(), all.size(), 1000, error)) << error;
  std::vector<uint8_t> back(256);
  size_t got = 0;
  while (got < back.size()) {
    const ssize_t n = ::read(pty.master, back.data() + got, back.size() - got);
    ASSERT_GT(n, 0);
    got += static_cast<size_t>(n);
  }
  EXPECT_EQ(back, all);
}

TEST(SerialPort, ReadTimesOutWhenNothingArrives) {
  Pty pty;
  std::string error;
  auto port = SerialPort::open(pty.slave_path, 115200, error);
  ASSERT_TRUE(port) << error;
  uint8_t b[8];
  const auto r = port->read(b, sizeof b, 20);
  EXPECT_EQ(r.status, ReadStatus::timeout);
  EXPECT_EQ(r.bytes, 0u);
  EXPECT_TRUE(port->is_open());
}

TEST(SerialPort, RefusesANonTtyNamingThePath) {
  const auto file = temp_path("rig-device-regular");
  { std::FILE* f = std::fopen(file.c_str(), "w"); ASSERT_NE(f, nullptr); std::fclose(f); }
  std::string error;
  EXPECT_FALSE(SerialPort::open(file.string(), 115200, error));
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("not a terminal"), std::string::npos) << error;
  std::filesystem::remove(file);

  error.clear();
  EXPECT_FALSE(SerialPort::open("/dev/null", 115200, error));  // a character device, not a tty
  EXPECT_NE(error.find("/dev/null"), std::string::npos) << error;
  EXPECT_NE(error.find("not a terminal"), std::string::npos) << error;

  error.clear();
  EXPECT_FALSE(SerialPort::open("/nonexistent/ttyUSB9", 115200, error));
  EXPECT_NE(error.find("/nonexistent/ttyUSB9"), std::string::npos) << error;
}

TEST(SerialPort, RefusesAFifoUnlessOpenedAsAStream) {
  const auto fifo = temp_path("rig-device-fifo");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string error;
  EXPECT_FALSE(SerialPort::open(fifo.string(), 115200, error));
  EXPECT_NE(error.find(fifo.string()), std::string::npos) << error;
  auto port = SerialPort::open_stream(fifo.string(), 115200, error);
  ASSERT_TRUE(port) << error;
  EXPECT_EQ(port->kind(), PortKind::fifo);
  const int writer = ::open(fifo.c_str(), O_WRONLY | O_CLOEXEC);
  ASSERT_GE(writer, 0);
  const uint8_t msg[3] = {1, 2, 3};
  ASSERT_EQ(::write(writer, msg, 3), 3);
  EXPECT_EQ(read_for(*port, 3, 1000), std::vector<uint8_t>({1, 2, 3}));
  ::close(writer);
  uint8_t b[8];
  const auto r = port->read(b, sizeof b, 1000);
  EXPECT_EQ(r.status, ReadStatus::hung_up) << to_string(r.status);
  std::filesystem::remove(fifo);
}

TEST(SerialPort, RefusesANonStandardBaudNamingTheValue) {
  Pty pty;
  std::string error;
  EXPECT_FALSE(SerialPort::open(pty.slave_path, 11520, error));
  EXPECT_NE(error.find("11520"), std::string::npos) << error;
  EXPECT_NE(error.find("115200"), std::string::npos) << error;  // the supported list
  auto port = SerialPort::open(pty.slave_path, 9600, error);
  ASSERT_TRUE(port) << error;
  error.clear();
  EXPECT_FALSE(port->set_baud(250000, error));
  EXPECT_NE(error.find("250000"), std::string::npos) << error;
  EXPECT_EQ(port->baud(), 9600u);
  ASSERT_TRUE(port->set_baud(460800, error)) << error;
  termios t{};
  ASSERT_EQ(tcgetattr(port->fd(), &t), 0);
  EXPECT_EQ(cfgetospeed(&t), static_cast<speed_t>(B460800));
}

TEST(SerialPort, FarEndClosingIsAHangUpAfterPendingBytesAreRead) {
  Pty pty;
  std::string error;
  auto port = SerialPort::open(pty.slave_path, 115200, error);
  ASSERT_TRUE(port) << error;
  const uint8_t msg[4] = {'l', 'a', 's', 't'};
  ASSERT_EQ(::write(pty.master, msg, 4), 4);
  EXPECT_EQ(read_for(*port, 4, 1000).size(), 4u);
  pty.close_master();  // the USB-serial adapter is unplugged
  uint8_t b[8];
  ReadResult r;
  for (int i = 0; i < 10 && r.status == ReadStatus::timeout; ++i) r = port->read(b, sizeof b, 100);
  EXPECT_EQ(r.status, ReadStatus::hung_up);
  EXPECT_NE(r.error.find(pty.slave_path), std::string::npos) << r.error;
  EXPECT_FALSE(port->is_open());
  EXPECT_EQ(port->hang_ups(), 1u);
  EXPECT_FALSE(port->write_all(msg, 4, 100, error));
  EXPECT_NE(error.find(pty.slave_path), std::string::npos) << error;
}

TEST(SerialPort, ReadAvailableTakesEverythingThatArrivedThenTheHangUpBehindIt) {
  Pty pty;
  std::string error;
  auto port = SerialPort::open(pty.slave_path, 115200, error);
  ASSERT_TRUE(port) << error;
  std::vector<uint8_t> sent(1500);  // more than one internal read of 512
  for (size_t i = 0; i < sent.size(); ++i) sent[i] = static_cast<uint8_t>(i * 7);
  ASSERT_EQ(::write(pty.master, sent.data(), sent.size()), static_cast<ssize_t>(sent.size()));
  pollfd p{port->fd(), POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 1000), 1);
  std::vector<uint8_t> got = {0xEE};  // appended to, not replaced
  for (int i = 0; i < 50 && got.size() < sent.size() + 1; ++i) {
    const ReadResult r = port->read_available(got);
    EXPECT_EQ(r.status, ReadStatus::timeout);
    if (got.size() < sent.size() + 1) ::poll(&p, 1, 20);
  }
  ASSERT_EQ(got.size(), sent.size() + 1);
  EXPECT_EQ(got[0], 0xEE);
  EXPECT_TRUE(std::equal(sent.begin(), sent.end(), got.begin() + 1));
  pty.close_master();
  ReadResult r;
  for (int i = 0; i < 10 && r.status == ReadStatus::timeout; ++i) {
    r = port->read_available(got);
    if (r.status == ReadStatus::timeout) ::poll(&p, 1, 100);
  }
  EXPECT_EQ(r.status, ReadStatus::hung_up);
  EXPECT_EQ(r.bytes, 0u);
  EXPECT_FALSE(port->is_open());
}

// A udev-style link (/dev/serial/by-id/...) that follows the adapter: after
// the hang-up, reopen fails while the device is absent and succeeds once the
// link names a device again.
TEST(SerialPort, ReopensUnderTheSamePathOnReconnect) {
  const auto link = temp_path("rig-device-by-id");
  std::filesystem::remove(link);
  auto first = std::make_unique<Pty>();
  std::filesystem::create_symlink(first->slave_path, link);
  std::string error;
  auto port = SerialPort::open(link.string(), 57600, error);
  ASSERT_TRUE(port) << error;
  first->close_master();
  uint8_t b[8];
  ReadResult r;
  for (int i = 0; i < 10 && r.status == ReadStatus::timeout; ++i) r = port->read(b, sizeof b, 100);
  ASSERT_EQ(r.status, ReadStatus::hung_up);
  first.reset();
  std::filesystem::remove(link);
  EXPECT_FALSE(port->reopen(error));
  EXPECT_NE(error.find(link.string()), std::string::npos) << error;
  EXPECT_FALSE(port->wait_reconnect(60, 20, error));
  EXPECT_NE(error.find("gave up"), std::string::npos) << error;

  Pty second;
  std::filesystem::create_symlink(second.slave_path, link);
  ASSERT_TRUE(port->wait_reconnect(1000, 20, error)) << error;
  EXPECT_TRUE(port->is_open());
  EXPECT_EQ(port->baud(), 57600u);
  const uint8_t msg[2] = {0xA5, 0x5A};
  ASSERT_EQ(::write(second.master, msg, 2), 2);
  EXPECT_EQ(read_for(*port, 2, 1000), std::vector<uint8_t>({0xA5, 0x5A}));
  std::filesystem::remove(link);
}

}  // namespace
}  // namespace rig::device
