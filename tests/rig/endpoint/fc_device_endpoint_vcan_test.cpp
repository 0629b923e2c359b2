// rig::endpoint::FcDeviceEndpoint on vcan0: sensor-bus requests answered,
// a delayed answer held until due, motor reports taken, both USARTs carried
// and a hang-up named. Label socketcan: .ci/steps/30-socketcan.sh runs it
// inside User-Mode Linux. The board's side is a PTY pair per USART and a
// raw socket on vcan0.
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "board_side.hpp"
#include "hal/host/can_link.hpp"
#include "protocols/lockstep.hpp"
#include "protocols/sensor_bus.hpp"

namespace {

using rig::endpoint::BusReplies;
using rig::endpoint::FcDeviceEndpoint;
using rig::endpoint::FreeRunOutput;
using rig::endpoint::testing::Pty;
using rig::endpoint::testing::wiring;

// Services the endpoint as the realtime loop does, `for_ms` of wall time;
// now_us is given by the caller's clock.
void pump(FcDeviceEndpoint& e, rig::endpoint::TimeUs now_us, FreeRunOutput& out, int for_ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(for_ms);
  std::vector<pollfd> fds;
  while (std::chrono::steady_clock::now() < until) {
    fds.clear();
    e.poll_fds(fds);
    const int pr = poll(fds.data(), fds.size(), 2);
    e.service(pr > 0 ? fds.data() : nullptr, now_us, out);
  }
}

std::vector<protocols::CanFrame> drain(hal::host::CanLink& board, int wait_ms) {
  std::vector<protocols::CanFrame> got;
  protocols::CanFrame f;
  while (board.receive(f, wait_ms) == hal::host::LinkRecv::frame) got.push_back(f);
  return got;
}

protocols::CanFrame frame(uint32_t id, uint8_t first_byte) {
  protocols::CanFrame f;
  f.id = id;
  f.extended = true;
  f.dlc = 2;
  f.data[0] = first_byte;
  f.data[1] = 0x5A;
  return f;
}

class FcDeviceEndpointOnVcan : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    board_ = hal::host::open_socketcan("vcan0", error);
    ASSERT_NE(board_, nullptr) << error;
    endpoint_ = FcDeviceEndpoint::open("fc-firmware", wiring(link_.path, console_.path, "vcan0"), error);
    ASSERT_NE(endpoint_, nullptr) << error;
  }
  Pty link_, console_;
  std::unique_ptr<hal::host::CanLink> board_;
  std::unique_ptr<FcDeviceEndpoint> endpoint_;
};

TEST_F(FcDeviceEndpointOnVcan, RequestsAreAnsweredMotorReportsTakenAndADelayedAnswerWaitsForItsTime) {
  // The handler answers each request with its first byte + 1, due when the
  // request's first byte says: 0 at once, 1 at t = 5000 us, 2 never.
  std::vector<uint8_t> seen_bus;
  endpoint_->set_bus_handler([&](uint8_t bus, rig::endpoint::TimeUs now_us, const protocols::CanFrame& in,
                                 BusReplies& replies) {
    seen_bus.push_back(bus);
    protocols::CanFrame out = in;
    out.data[0] = static_cast<uint8_t>(in.data[0] + 1);
    if (in.data[0] == 2) {
      replies.due_us = protocols::lockstep::kBusReplyNever;
      return;
    }
    replies.frames.push_back(out);
    if (in.data[0] == 1) replies.due_us = now_us + 5000;
  });
  protocols::MotorReport m;
  m.node = 1;
  m.sequence = 7;
  m.pulse_us[0] = 1100;
  m.pulse_us[3] = 1900;
  ASSERT_TRUE(board_->send(frame(0x123, 0)));
  ASSERT_TRUE(board_->send(protocols::encode_motor_report(m)));
  ASSERT_TRUE(board_->send(frame(0x124, 1)));
  ASSERT_TRUE(board_->send(frame(0x125, 2)));
  FreeRunOutput out;
  pump(*endpoint_, 1000, out, 100);
  // At t = 1000 us: the first answer only.
  auto got = drain(*board_, 20);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 0x123u);
  EXPECT_EQ(got[0].data[0], 1);
  ASSERT_EQ(out.motors.size(), 1u);
  EXPECT_EQ(out.motors[0].sequence, 7);
  EXPECT_EQ(out.motors[0].pulse_us[0], 1100);
  EXPECT_EQ(out.motors[0].pulse_us[3], 1900);
  EXPECT_EQ(seen_bus, (std::vector<uint8_t>{1, 1, 1}));
  // At t = 5999 us still held; at 6000 us sent.
  pump(*endpoint_, 5999, out, 30);
  EXPECT_TRUE(drain(*board_, 20).empty());
  pump(*endpoint_, 6000, out, 30);
  got = drain(*board_, 20);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 0x124u);
  EXPECT_EQ(got[0].data[0], 2);
  // The silent device's request was never answered.
  pump(*endpoint_, 1'000'000, out, 30);
  EXPECT_TRUE(drain(*board_, 20).empty());
  const auto& c = endpoint_->counts();
  EXPECT_EQ(c.can_frames_received, 4u);
  EXPECT_EQ(c.can_frames_sent, 2u);
  EXPECT_EQ(c.answers_held, 1u);
  EXPECT_EQ(c.answers_never, 1u);
  EXPECT_EQ(c.motor_reports, 1u);
  EXPECT_EQ(c.can_frames_rejected, 0u);
  EXPECT_TRUE(endpoint_->failure().empty()) << endpoint_->failure();
}

TEST_F(FcDeviceEndpointOnVcan, BothUsartsCarryBytesBothWaysAndAHangUpIsNamed) {
  std::string error;
  const uint8_t mission[] = {'a', 'r', 'm', '\n'};
  ASSERT_TRUE(endpoint_->write_usart(3, mission, sizeof mission, error)) << error;
  const uint8_t command[] = {0xA5, 0x01};
  ASSERT_TRUE(endpoint_->write_usart(2, command, sizeof command, error)) << error;
  EXPECT_FALSE(endpoint_->write_usart(1, command, sizeof command, error));
  EXPECT_NE(error.find("USART1 is not wired"), std::string::npos) << error;
  uint8_t buf[16];
  pollfd p{console_.master, POLLIN, 0};
  ASSERT_EQ(poll(&p, 1, 1000), 1);
  EXPECT_EQ(read(console_.master, buf, sizeof buf), 4);
  p.fd = link_.master;
  ASSERT_EQ(poll(&p, 1, 1000), 1);
  EXPECT_EQ(read(link_.master, buf, sizeof buf), 2);
  ASSERT_EQ(write(console_.master, "fc: boot\n", 9), 9);
  ASSERT_EQ(write(link_.master, "\x5a", 1), 1);
  FreeRunOutput out;
  pump(*endpoint_, 2000, out, 100);
  EXPECT_EQ(std::string(out.rx[2].begin(), out.rx[2].end()), "fc: boot\n");
  EXPECT_EQ(out.rx[1], (std::vector<uint8_t>{0x5a}));
  // The console's adapter goes away: its master closes.
  close(console_.slave);
  console_.slave = -1;
  close(console_.master);
  console_.master = -1;
  pump(*endpoint_, 3000, out, 100);
  EXPECT_NE(endpoint_->failure().find("hung up"), std::string::npos) << endpoint_->failure();
  EXPECT_NE(endpoint_->failure().find(console_.path), std::string::npos) << endpoint_->failure();
  EXPECT_FALSE(endpoint_->alive());
}

}  // namespace
