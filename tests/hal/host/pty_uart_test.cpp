// hal/host/src/pty_uart.cpp, receive side, against a PTY pair standing in
// for the rig: each byte a Grant's rx run names becomes readable at its own
// time; the run's line_flags are counted as the STM32 driver counts SR's
// flags (framing and parity errors lose the byte, noise keeps it), and a
// full ring loses later bytes as rx_overruns. Simulated time only.
#include "pty_uart.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tty_io.hpp"

namespace {

namespace ls = protocols::lockstep;

class FakeClock final : public hal::Clock {
 public:
  hal::TimeUs now_us() const override { return now_; }
  void sleep_until_us(hal::TimeUs t_us) override { now_ = t_us > now_ ? t_us : now_; }
  hal::TimeUs now_ = 0;
};

constexpr uint32_t kSpacingNs = 86806;  // 115200 baud, 8N1

// A PTY pair: the test writes the rig's side (master), the port reads the slave.
struct Pty {
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    EXPECT_GE(master, 0);
    EXPECT_EQ(::grantpt(master), 0);
    EXPECT_EQ(::unlockpt(master), 0);
    std::string error;
    slave = hal::host::open_tty_raw(::ptsname(master), 115200, error);
    EXPECT_GE(slave, 0) << error;
  }
  ~Pty() { ::close(master); }
  void put(const std::vector<uint8_t>& bytes) const {
    ASSERT_EQ(::write(master, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  int master = -1;
  int slave = -1;
};

std::vector<uint8_t> read_all(hal::host::PtyUart& uart) {
  std::vector<uint8_t> out(512);
  out.resize(uart.read(out.data(), out.size()));
  return out;
}

}  // namespace

TEST(PtyUart, LineFlagsAreCountedAsTheStm32DriverCountsThem) {
  Pty pty;
  FakeClock clock;
  hal::host::PtyUart uart(2, pty.slave, 115200, clock, true, 1000);
  pty.put({'a', 'b', 0x00, 'n', 'p', 'c'});
  ls::Grant g;
  g.sequence = 1;
  g.end_us = 1000;
  g.n_rx_runs = 5;
  g.rx_runs[0] = {2, 2, kSpacingNs, 100};                             // a, b clean
  g.rx_runs[1] = {2, 1, kSpacingNs, 300, ls::kLineFramingError};      // a garbled character
  g.rx_runs[2] = {2, 1, kSpacingNs, 400, ls::kLineNoise};             // noisy but kept
  g.rx_runs[3] = {2, 1, kSpacingNs, 500, ls::kLineParityError | ls::kLineNoise};
  g.rx_runs[4] = {2, 1, kSpacingNs, 600};
  std::string error;
  ASSERT_TRUE(uart.on_grant(g, error)) << error;

  clock.now_ = 350;  // the framing error has completed, the rest not yet
  EXPECT_EQ(read_all(uart), (std::vector<uint8_t>{'a', 'b'}));
  EXPECT_EQ(uart.stats().framing_errors, 1u);
  EXPECT_EQ(uart.stats().noise_errors, 0u);

  clock.now_ = 1000;
  EXPECT_EQ(read_all(uart), (std::vector<uint8_t>{'n', 'c'}));
  const hal::UartStats s = uart.stats();
  EXPECT_EQ(s.rx_bytes, 4u);
  EXPECT_EQ(s.framing_errors, 1u);
  EXPECT_EQ(s.noise_errors, 2u);
  EXPECT_EQ(s.parity_errors, 1u);
  EXPECT_EQ(s.rx_overruns, 0u);
}

TEST(PtyUart, AnUnreadNoisyByteIsCountedOnce) {
  Pty pty;
  FakeClock clock;
  hal::host::PtyUart uart(2, pty.slave, 115200, clock, true, 1000);
  pty.put({'x', 'y'});
  ls::Grant g;
  g.sequence = 1;
  g.end_us = 1000;
  g.n_rx_runs = 1;
  g.rx_runs[0] = {2, 2, kSpacingNs, 100, ls::kLineNoise};
  std::string error;
  ASSERT_TRUE(uart.on_grant(g, error)) << error;
  clock.now_ = 1000;
  uint8_t one = 0;
  ASSERT_EQ(uart.read(&one, 1), 1u);
  EXPECT_EQ(one, 'x');
  ASSERT_EQ(uart.read(&one, 1), 1u);
  EXPECT_EQ(one, 'y');
  EXPECT_EQ(uart.stats().noise_errors, 2u) << "each noisy byte once, however many reads it waited";
}

TEST(PtyUart, DiscardedBytesTakeNoRoomInTheRing) {
  Pty pty;
  FakeClock clock;
  hal::host::PtyUart uart(2, pty.slave, 115200, clock, true, 1000);
  constexpr size_t kRing = hal::host::PtyUart::kRxRingBytes;
  // A ring's worth of good bytes, then framing errors, then two more good
  // bytes: on the board the errored bytes never reach the ring, so only the
  // last two good ones overrun it.
  std::vector<uint8_t> bytes(kRing + 10 + 2, 'g');
  pty.put(bytes);
  ls::Grant g;
  g.sequence = 1;
  g.end_us = 100'000;
  g.n_rx_runs = 3;
  g.rx_runs[0] = {2, static_cast<uint16_t>(kRing), kSpacingNs, 100};
  g.rx_runs[1] = {2, 10, kSpacingNs, 40'000, ls::kLineFramingError};
  g.rx_runs[2] = {2, 2, kSpacingNs, 50'000};
  std::string error;
  ASSERT_TRUE(uart.on_grant(g, error)) << error;
  clock.now_ = 100'000;
  EXPECT_EQ(read_all(uart).size(), kRing);
  EXPECT_EQ(uart.stats().framing_errors, 10u);
  EXPECT_EQ(uart.stats().rx_overruns, 2u);
}
