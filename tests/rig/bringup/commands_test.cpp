// monitor, probe and replay-link against PTY pairs: the test holds the
// master (the board's side), the command opens the slave by path.
#include "rig/bringup/commands.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "frames.hpp"

namespace rig::bringup {
namespace {

using namespace std::chrono_literals;

struct Pty {
  int master = -1;
  std::string slave;
  Pty() {
    int s = -1;
    char name[128] = {};
    if (::openpty(&master, &s, name, nullptr, nullptr) != 0) return;
    slave = name;
    // Kept open by the test until the command has opened the slave, so the
    // master never sees a hang-up before the command starts.
    slave_fd = s;
  }
  ~Pty() {
    close_master();
    if (slave_fd >= 0) ::close(slave_fd);
  }
  void close_master() {
    if (master >= 0) ::close(master);
    master = -1;
  }
  int slave_fd = -1;
};

// Captures what a command prints.
struct Captured {
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  ~Captured() {
    std::fclose(out);
    std::fclose(err);
  }
  CommandIo io() const { return {out, err, nullptr}; }
  static std::string read_all(std::FILE* f) {
    std::fflush(f);
    std::rewind(f);
    std::string s;
    char b[4096];
    size_t n;
    while ((n = std::fread(b, 1, sizeof b, f)) > 0) s.append(b, n);
    return s;
  }
  std::string stdout_text() const { return read_all(out); }
  std::string stderr_text() const { return read_all(err); }
};

void write_all(int fd, const std::vector<uint8_t>& b) {
  size_t done = 0;
  while (done < b.size()) {
    const ssize_t n = ::write(fd, b.data() + done, b.size() - done);
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

// Waits until the command has the slave open with our settings (raw), so
// bytes written before it would not be flushed by its open.
void wait_until_raw(int master) {
  for (int i = 0; i < 200; ++i) {
    termios t{};
    if (tcgetattr(master, &t) == 0 && (t.c_lflag & ICANON) == 0) return;
    std::this_thread::sleep_for(5ms);
  }
}

std::vector<uint8_t> detector_stream(uint32_t results, bool faulty) {
  std::vector<uint8_t> bytes;
  for (uint32_t s = 0; s < results; ++s) {
    auto f = test::result_frame(s);
    if (faulty && s == 2) f[f.size() - 1] ^= 0xff;  // CRC byte corrupted
    test::append(bytes, f);
    if (faulty && s == 4) test::append(bytes, {0x5a, 0xa5, 0x00, 0x42, 0x99});  // line noise
  }
  test::append(bytes, test::heartbeat_frame(1000000));
  return bytes;
}

TEST(MonitorCommand, CleanDetectorLinkDecodesEveryFrameAndExitsZero) {
  Pty pty;
  ASSERT_GE(pty.master, 0);
  std::thread board([&] {
    wait_until_raw(pty.master);
    write_all(pty.master, detector_stream(10, false));
  });
  const auto csv = std::filesystem::temp_directory_path() / ("monitor-" + std::to_string(::getpid()) + ".csv");
  Captured c;
  const int rc = monitor_command({pty.slave, "--as", "detector", "--count", "11", "--seconds", "20", "--csv",
                                  csv.string()},
                                 c.io());
  board.join();
  const auto out = c.stdout_text();
  EXPECT_EQ(rc, exit_code::ok) << out << c.stderr_text();
  EXPECT_NE(out.find(" result seq=9 "), std::string::npos) << out;
  EXPECT_NE(out.find(" heartbeat uptime_us=1000000 "), std::string::npos) << out;
  EXPECT_NE(out.find("# detector: 11 good, 0 bad frames"), std::string::npos) << out;
  std::ifstream f(csv);
  std::string line;
  size_t rows = 0;
  while (std::getline(f, line)) ++rows;
  EXPECT_EQ(rows, 12u);  // header + 11 frames
  std::filesystem::remove(csv);
}

TEST(MonitorCommand, FaultyLinkCountsBadFramesAndExitsThree) {
  Pty pty;
  std::thread board([&] {
    wait_until_raw(pty.master);
    write_all(pty.master, detector_stream(10, true));
  });
  Captured c;
  const int rc = monitor_command({pty.slave, "--as", "detector", "--count", "10", "--seconds", "20"}, c.io());
  board.join();
  const auto out = c.stdout_text();
  EXPECT_EQ(rc, exit_code::bad_frames) << out;
  EXPECT_NE(out.find("# detector: 10 good, 1 bad frames, "), std::string::npos) << out;
  EXPECT_EQ(out.find(" result seq=2 "), std::string::npos) << out;
}

TEST(MonitorCommand, HangUpWithoutReconnectExitsFourAfterPrintingCounts) {
  Pty pty;
  std::thread board([&] {
    wait_until_raw(pty.master);
    write_all(pty.master, test::result_frame(0));
    std::this_thread::sleep_for(100ms);
    ::close(pty.slave_fd);
    pty.slave_fd = -1;
    pty.close_master();  // the adapter is unplugged
  });
  Captured c;
  const int rc = monitor_command({pty.slave, "--as", "detector", "--seconds", "20"}, c.io());
  board.join();
  EXPECT_EQ(rc, exit_code::hung_up) << c.stdout_text() << c.stderr_text();
  EXPECT_NE(c.stdout_text().find("# detector: 1 good, 0 bad frames"), std::string::npos) << c.stdout_text();
  EXPECT_NE(c.stdout_text().find("1 hang-ups"), std::string::npos) << c.stdout_text();
  EXPECT_NE(c.stderr_text().find("hung up"), std::string::npos) << c.stderr_text();
}

// An adapter unplugged and plugged back in under the same by-id link:
// with --reconnect-s the monitor reopens it and goes on counting.
TEST(MonitorCommand, ReconnectsUnderTheSamePathWhenAsked) {
  const auto link = std::filesystem::temp_directory_path() / ("monitor-by-id-" + std::to_string(::getpid()));
  std::filesystem::remove(link);
  auto first = std::make_unique<Pty>();
  std::filesystem::create_symlink(first->slave, link);
  std::unique_ptr<Pty> second;
  std::thread board([&] {
    wait_until_raw(first->master);
    write_all(first->master, test::result_frame(1));
    std::this_thread::sleep_for(100ms);
    // Unplugged: the by-id link goes first, as udev removes it, so the
    // monitor cannot reopen the dying PTY (which would hang up a second time).
    std::filesystem::remove(link);
    ::close(first->slave_fd);
    first->slave_fd = -1;
    first->close_master();
    std::this_thread::sleep_for(300ms);
    second = std::make_unique<Pty>();
    std::filesystem::create_symlink(second->slave, link);  // plugged back in
    wait_until_raw(second->master);
    write_all(second->master, test::result_frame(2));
  });
  Captured c;
  const int rc = monitor_command({link.string(), "--as", "detector", "--count", "2", "--seconds", "20",
                                  "--reconnect-s", "10"},
                                 c.io());
  board.join();
  EXPECT_EQ(rc, exit_code::ok) << c.stdout_text() << c.stderr_text();
  EXPECT_NE(c.stdout_text().find("# detector: 2 good, 0 bad frames"), std::string::npos) << c.stdout_text();
  EXPECT_NE(c.stdout_text().find(" 1 hang-ups"), std::string::npos) << c.stdout_text();
  EXPECT_NE(c.stderr_text().find("reopened after a hang-up"), std::string::npos) << c.stderr_text();
  std::filesystem::remove(link);
}

// A recorded stream fed through a FIFO (cat capture.bin > fifo): the
// writer closing is the end of the stream, not a lost device.
TEST(MonitorCommand, AFifoIsReadToItsEnd) {
  const auto fifo = std::filesystem::temp_directory_path() / ("monitor-" + std::to_string(::getpid()) + ".fifo");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY | O_CLOEXEC);  // waits for the monitor to open it
    if (fd < 0) return;
    write_all(fd, detector_stream(5, true));
    ::close(fd);
  });
  Captured c;
  const int rc = monitor_command({fifo.string(), "--as", "detector", "--seconds", "20"}, c.io());
  writer.join();
  EXPECT_EQ(rc, exit_code::bad_frames) << c.stdout_text() << c.stderr_text();
  EXPECT_NE(c.stdout_text().find("# detector: 5 good, 1 bad frames"), std::string::npos) << c.stdout_text();
  EXPECT_NE(c.stdout_text().find(" 0 hang-ups"), std::string::npos) << c.stdout_text();
  std::filesystem::remove(fifo);
}

// A FILE* that hands the text written so far to `on_text` at every write
// (unbuffered), so that a test acts the moment a command prints something.
struct WatchedFile {
  std::string text;
  std::function<void(const std::string&)> on_text;
  std::FILE* f = nullptr;
  explicit WatchedFile(std::function<void(const std::string&)> cb) : on_text(std::move(cb)) {
    cookie_io_functions_t fns{};
    fns.write = [](void* cookie, const char* buf, size_t n) -> ssize_t {
      auto* w = static_cast<WatchedFile*>(cookie);
      w->text.append(buf, n);
      w->on_text(w->text);
      return static_cast<ssize_t>(n);
    };
    f = ::fopencookie(this, "w", fns);
    if (f != nullptr) std::setvbuf(f, nullptr, _IONBF, 0);
  }
  ~WatchedFile() {
    if (f != nullptr) std::fclose(f);
  }
};

// No clock in it: the board sends once the monitor says its port is open,
// and the interrupt comes once the monitor has printed the frame, both from
// the monitor's own writes (--seconds only bounds a monitor that ignored the flag).
TEST(MonitorCommand, StopsOnTheInterruptFlagWithCounts) {
  Pty pty;
  volatile std::sig_atomic_t stop = 0;
  bool sent = false;
  WatchedFile err([&](const std::string& t) {
    if (!sent && t.find(" as telemetry\n") != std::string::npos) {
      sent = true;
      write_all(pty.master, test::attitude_packet(5));
    }
  });
  WatchedFile out([&](const std::string& t) {
    if (t.find(" attitude time_ms=5 ") != std::string::npos) stop = 1;  // what SIGINT's handler sets
  });
  ASSERT_NE(err.f, nullptr);
  ASSERT_NE(out.f, nullptr);
  const CommandIo io{out.f, err.f, &stop};
  const int rc = monitor_command({pty.slave, "--as", "telemetry", "--seconds", "30"}, io);
  EXPECT_TRUE(sent) << err.text;
  EXPECT_EQ(rc, exit_code::ok) << err.text;
  EXPECT_NE(out.text.find(" attitude time_ms=5 "), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("# telemetry: 1 good, 0 bad frames"), std::string::npos) << out.text;
  // It stopped on the flag, not at the --seconds bound.
  EXPECT_EQ(out.text.find(" in 30.0 s"), std::string::npos) << out.text;
}

TEST(MonitorCommand, BadCommandLinesExitTwoAndMissingDevicesOne) {
  Captured c;
  EXPECT_EQ(monitor_command({"/dev/null"}, c.io()), exit_code::usage);  // no --as
  EXPECT_EQ(monitor_command({"/dev/null", "--as", "radio"}, c.io()), exit_code::usage);
  EXPECT_EQ(monitor_command({"/dev/null", "--as", "console", "--bogus", "1"}, c.io()), exit_code::usage);
  EXPECT_EQ(monitor_command({"/nonexistent/tty", "--as", "console"}, c.io()), exit_code::failed);
  EXPECT_NE(c.stderr_text().find("/nonexistent/tty"), std::string::npos);
  EXPECT_NE(c.stderr_text().find("'radio'"), std::string::npos);
}

// A board that talks only at `baud`: at any other rate the host reads noise
// (what a wrong rate on a real UART gives). On a PTY the master reads the
// slave's line settings, which is how the stand-in knows the host's rate.
void board_at(int master, speed_t baud, const std::vector<uint8_t>& message, std::atomic<bool>& done) {
  uint32_t noise = 12345;
  while (!done) {
    termios t{};
    if (tcgetattr(master, &t) != 0) return;
    if (cfgetospeed(&t) == baud) {
      write_all(master, message);
    } else {
      std::vector<uint8_t> junk(40);
      for (auto& b : junk) b = static_cast<uint8_t>((noise = noise * 1103515245u + 12345u) >> 16);
      write_all(master, junk);
    }
    std::this_thread::sleep_for(10ms);
  }
}

TEST(ProbeCommand, FindsADetectorTalkingAt57600) {
  Pty pty;
  std::atomic<bool> done{false};
  std::vector<uint8_t> msg = test::result_frame(1);
  test::append(msg, test::heartbeat_frame(7));
  std::thread board([&] { board_at(pty.master, B57600, msg, done); });
  Captured c;
  const int rc = probe_command({pty.slave, "--listen-ms", "150"}, c.io());
  done = true;
  board.join();
  const auto out = c.stdout_text();
  EXPECT_EQ(rc, exit_code::found_detector) << out;
  EXPECT_NE(out.find("detector link (results and heartbeats) at 57600 baud"), std::string::npos) << out;
  EXPECT_NE(out.find(" 115200 baud: "), std::string::npos) << out;  // tried first, found nothing
}

TEST(ProbeCommand, FindsTelemetryAndConsoleText) {
  {
    Pty pty;
    std::atomic<bool> done{false};
    std::thread board([&] { board_at(pty.master, B115200, test::attitude_packet(1), done); });
    Captured c;
    const int rc = probe_command({pty.slave, "--listen-ms", "150"}, c.io());
    done = true;
    board.join();
    EXPECT_EQ(rc, exit_code::found_telemetry) << c.stdout_text();
  }
  {
    Pty pty;
    std::atomic<bool> done{false};
    const std::string line = "fc: mode hover armed 1 loop 2000 us\r\n";
    std::thread board([&] { board_at(pty.master, B230400, {line.begin(), line.end()}, done); });
    Captured c;
    const int rc = probe_command({pty.slave, "--listen-ms", "150"}, c.io());
    done = true;
    board.join();
    EXPECT_EQ(rc, exit_code::found_console) << c.stdout_text();
    EXPECT_NE(c.stdout_text().find("console text at 230400 baud"), std::string::npos) << c.stdout_text();
  }
}

TEST(ProbeCommand, NoiseOnlyIsNothingFoundAndAMissingDeviceFails) {
  Pty pty;
  std::atomic<bool> done{false};
  std::thread board([&] { board_at(pty.master, B0, {}, done); });  // never at a real rate: noise only
  Captured c;
  EXPECT_EQ(probe_command({pty.slave, "--listen-ms", "40"}, c.io()), exit_code::nothing_found) << c.stdout_text();
  done = true;
  board.join();
  EXPECT_EQ(probe_command({"/nonexistent/ttyACM3"}, c.io()), exit_code::failed);
  EXPECT_EQ(probe_command({}, c.io()), exit_code::usage);
}

std::filesystem::path write_log(const std::string& body) {
  const auto p = std::filesystem::temp_directory_path() / ("replay-" + std::to_string(::getpid()) + ".log");
  std::ofstream(p) << "# rig_links log v1 link=detector_fc a=detector b=fc baud=115200 framing=8N1 latency_ns=0 "
                      "paced=1 seed=11\n"
                   << body;
  return p;
}

TEST(ReplayLinkCommand, PlaysTheDetectorsDeliveredBytesAtTheirTimes) {
  // Three detector writes (the second lost a byte on the line, so what it
  // delivered differs from what it sent) and one FC write that is not played.
  const auto log = write_log(
      "1.000000000 detector>fc sent=a55a01 delivered=a55a01 first=1.000086806 last=1.000260418 faults=-\n"
      "1.010000000 fc>detector sent=0102 delivered=0102 first=1.010086806 last=1.010173612 faults=-\n"
      "1.100000000 detector>fc sent=101112 delivered=1012 first=1.100086806 last=1.100173612 faults=chars_dropped:1\n"
      "1.300000000 detector>fc sent=ff delivered=ff first=1.300086806 last=1.300086806 faults=-\n");
  Pty pty;
  std::vector<uint8_t> got;
  std::atomic<bool> done{false};
  std::chrono::steady_clock::time_point first_at, last_at;
  std::thread board([&] {
    uint8_t b[64];
    while (!done || got.size() < 6) {
      const ssize_t n = ::read(pty.master, b, sizeof b);
      if (n <= 0) break;
      if (got.empty()) first_at = std::chrono::steady_clock::now();
      got.insert(got.end(), b, b + n);
      last_at = std::chrono::steady_clock::now();
      if (got.size() >= 6) break;
    }
  });
  Captured c;
  const int rc = replay_link_command({log.string(), pty.slave, "--speed", "0.5"}, c.io());
  done = true;
  board.join();
  EXPECT_EQ(rc, exit_code::ok) << c.stderr_text();
  EXPECT_EQ(got, std::vector<uint8_t>({0xa5, 0x5a, 0x01, 0x10, 0x12, 0xff}));
  // 0.3 s of log at half speed: the last byte 0.6 s after the first, two-sided.
  const double span_s = std::chrono::duration<double>(last_at - first_at).count();
  EXPECT_GT(span_s, 0.55);
  EXPECT_LT(span_s, 0.9);
  EXPECT_NE(c.stdout_text().find("replay-link: 6 bytes written"), std::string::npos) << c.stdout_text();
  std::filesystem::remove(log);
}

TEST(ReplayLinkCommand, ABadLogLineIsNamedByLineAndColumn) {
  const auto log = write_log("1.000000000 detector>fc sent=zz delivered=- first=- last=- faults=-\n");
  Pty pty;
  Captured c;
  EXPECT_EQ(replay_link_command({log.string(), pty.slave}, c.io()), exit_code::usage);
  EXPECT_NE(c.stderr_text().find(log.string() + ":2:"), std::string::npos) << c.stderr_text();
  EXPECT_EQ(replay_link_command({"/nonexistent.log", pty.slave}, c.io()), exit_code::failed);
  EXPECT_EQ(replay_link_command({log.string()}, c.io()), exit_code::usage);
  std::filesystem::remove(log);
}

}  // namespace
}  // namespace rig::bringup
