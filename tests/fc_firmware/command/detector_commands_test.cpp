// Detector link handling: what is acted on, and every way a frame is refused.
#include "fc/command/detector_commands.hpp"

#include <gtest/gtest.h>

#include <iterator>
#include <vector>

namespace {

using fc::command::DetectorCommands;
using protocols::EscapeCommand;

std::vector<uint8_t> frame(uint32_t seq, uint64_t capture_us, bool collision, EscapeCommand escape) {
  protocols::LgmdResult r;
  r.seq = seq;
  r.capture_time_us = capture_us;
  r.collision = collision;
  r.spike = collision;
  r.escape = escape;
  std::vector<uint8_t> out(protocols::kDetectorLinkMaxFrameBytes);
  out.resize(protocols::encode_lgmd_result(r, out.data(), out.size()));
  return out;
}

struct Link {
  fc::Params p;
  DetectorCommands cmd{p};
  uint64_t now = 1000000;
  // delivers a frame 5 ms after its capture (processing + transfer), then one loop later
  void deliver(const std::vector<uint8_t>& bytes) {
    cmd.feed(bytes.data(), bytes.size(), now);
    cmd.update(now);
  }
  void advance_ms(uint64_t ms) {
    for (uint64_t i = 0; i < ms / 2; ++i) { now += 2000; cmd.update(now); }
  }
};

TEST(DetectorCommands, ConfirmedCollisionsGiveTheExpectedVelocityOfAlgorithm1) {
  struct Want { EscapeCommand c; float y, z; };  // in units of speed0
  const Want cases[] = {{EscapeCommand::up, 0.0f, 1.0f}, {EscapeCommand::down, 0.0f, -1.0f},
                        {EscapeCommand::left, 1.0f, 0.0f}, {EscapeCommand::right, -1.0f, 0.0f}};
  for (const Want& unit : cases) {
    Link l;
    const Want w{unit.c, unit.y * l.p.speed0_mps, unit.z * l.p.speed0_mps};
    l.deliver(frame(1, l.now - 5000, true, w.c));
    ASSERT_TRUE(l.cmd.demand().active);
    EXPECT_EQ(l.cmd.demand().command, w.c);
    EXPECT_FLOAT_EQ(l.cmd.demand().body_velocity_mps.x, 0.0f);
    EXPECT_FLOAT_EQ(l.cmd.demand().body_velocity_mps.y, w.y);
    EXPECT_FLOAT_EQ(l.cmd.demand().body_velocity_mps.z, w.z);
    EXPECT_EQ(l.cmd.stats().accepted, 1u);
    EXPECT_TRUE(l.cmd.link_alive());
  }
}

TEST(DetectorCommands, NoCollisionNoDemand) {
  Link l;
  l.deliver(frame(1, l.now - 5000, false, EscapeCommand::none));
  EXPECT_FALSE(l.cmd.demand().active);
  EXPECT_TRUE(l.cmd.link_alive());
}

TEST(DetectorCommands, EscapeIsHeldForTheMinimumTimeThenReleased) {
  Link l;
  l.deliver(frame(1, l.now - 5000, true, EscapeCommand::left));
  l.advance_ms(34);
  l.deliver(frame(2, l.now - 5000, false, EscapeCommand::none));  // clear already: still held
  EXPECT_TRUE(l.cmd.demand().active);
  l.advance_ms(static_cast<uint64_t>(l.p.escape_min_hold_ms) - 40);
  EXPECT_TRUE(l.cmd.demand().active);
  l.advance_ms(10);
  EXPECT_FALSE(l.cmd.demand().active);
  EXPECT_EQ(l.cmd.stats().escapes_started, 1u);
}

TEST(DetectorCommands, AnEscapeKeepsItsDirectionWhileItLasts) {
  Link l;
  l.deliver(frame(1, l.now - 5000, true, EscapeCommand::right));
  l.advance_ms(34);
  l.deliver(frame(2, l.now - 5000, true, EscapeCommand::up));  // the vehicle's own motion
  EXPECT_EQ(l.cmd.demand().command, EscapeCommand::right);
  EXPECT_FLOAT_EQ(l.cmd.demand().body_velocity_mps.y, -l.p.speed0_mps);
  EXPECT_FLOAT_EQ(l.cmd.demand().body_velocity_mps.z, 0.0f);
  EXPECT_EQ(l.cmd.stats().direction_changes_ignored, 1u);
  // ... but it extends the hold, and once released a new escape may go elsewhere.
  l.advance_ms(static_cast<uint64_t>(l.p.escape_min_hold_ms) - 10);
  EXPECT_TRUE(l.cmd.demand().active);
  l.advance_ms(20);
  EXPECT_FALSE(l.cmd.demand().active);
  l.deliver(frame(3, l.now - 5000, true, EscapeCommand::up));
  EXPECT_EQ(l.cmd.demand().command, EscapeCommand::up);
  EXPECT_EQ(l.cmd.stats().escapes_started, 2u);
}

TEST(DetectorCommands, CorruptedFrameIsDroppedAndCountedEveryByte) {
  const auto good = frame(1, 995000, true, EscapeCommand::right);
  for (size_t i = 0; i < good.size(); ++i) {
    Link l;
    auto bad = good;
    bad[i] ^= 0x10;
    l.deliver(bad);
    l.advance_ms(20);
    EXPECT_FALSE(l.cmd.demand().active) << "acted on a frame corrupted at byte " << i;
    EXPECT_EQ(l.cmd.stats().accepted, 0u) << "byte " << i;
    EXPECT_GT(l.cmd.crc_errors() + l.cmd.framing_errors() + l.cmd.link_stats().framing.garbage_bytes, 0u)
        << "corruption at byte " << i << " went uncounted";
  }
}

TEST(DetectorCommands, TruncatedFrameIsDroppedAndCounted) {
  Link l;
  auto cut = frame(1, l.now - 5000, true, EscapeCommand::up);
  cut.resize(cut.size() - 3);
  l.deliver(cut);
  l.advance_ms(20);  // the line stays idle: the partial frame is given up
  EXPECT_FALSE(l.cmd.demand().active);
  EXPECT_EQ(l.cmd.link_stats().framing.truncated, 1u);
  EXPECT_GE(l.cmd.framing_errors(), 1u);
  // and the next good frame is taken
  l.deliver(frame(2, l.now - 5000, true, EscapeCommand::up));
  EXPECT_TRUE(l.cmd.demand().active);
}

TEST(DetectorCommands, TruncatedFrameFollowedAtOnceByAGoodOne) {
  Link l;
  auto bytes = frame(1, l.now - 5000, true, EscapeCommand::up);
  bytes.resize(20);
  const auto next = frame(2, l.now - 4000, false, EscapeCommand::none);
  bytes.insert(bytes.end(), next.begin(), next.end());
  l.deliver(bytes);
  EXPECT_FALSE(l.cmd.demand().active);  // the cut one asked for an escape: never acted on
  EXPECT_EQ(l.cmd.stats().accepted, 1u);
  EXPECT_EQ(l.cmd.last_result().seq, 2u);
  EXPECT_GE(l.cmd.crc_errors() + l.cmd.framing_errors(), 1u);
}

TEST(DetectorCommands, DuplicatedFrameIsCountedAndChangesNothing) {
  Link l;
  l.deliver(frame(7, l.now - 5000, false, EscapeCommand::none));
  const auto dup = frame(7, l.now - 5000, true, EscapeCommand::left);  // same seq, different content
  l.deliver(dup);
  EXPECT_FALSE(l.cmd.demand().active);
  EXPECT_EQ(l.cmd.stats().duplicates, 1u);
  EXPECT_EQ(l.cmd.stats().accepted, 1u);
}

TEST(DetectorCommands, OutOfOrderFrameIsStale) {
  Link l;
  l.deliver(frame(10, l.now - 5000, false, EscapeCommand::none));
  l.advance_ms(10);
  l.deliver(frame(9, l.now - 40000, true, EscapeCommand::down));
  EXPECT_FALSE(l.cmd.demand().active);
  EXPECT_EQ(l.cmd.stats().stale, 1u);
}

TEST(DetectorCommands, LateFrameIsStaleEvenWithANewSequenceNumber) {
  Link l;
  l.deliver(frame(1, l.now - 5000, false, EscapeCommand::none));  // sets the link's delay: 5 ms
  l.advance_ms(100);
  // captured 300 ms ago, delivered only now (held up in a buffer somewhere)
  l.deliver(frame(2, l.now - 300000, true, EscapeCommand::left));
  EXPECT_FALSE(l.cmd.demand().active);
  EXPECT_EQ(l.cmd.stats().stale, 1u);
  // a fresh one right after is fine
  l.deliver(frame(3, l.now - 6000, true, EscapeCommand::left));
  EXPECT_TRUE(l.cmd.demand().active);
}

TEST(DetectorCommands, InconsistentFrameIsRefused) {
  Link l;
  l.deliver(frame(1, l.now - 5000, true, EscapeCommand::none));
  l.deliver(frame(2, l.now - 5000, false, EscapeCommand::right));
  EXPECT_FALSE(l.cmd.demand().active);
  EXPECT_EQ(l.cmd.stats().inconsistent, 2u);
}

TEST(DetectorCommands, SilenceMarksTheLinkDeadWithinItsTimeout) {
  Link l;
  l.deliver(frame(1, l.now - 5000, false, EscapeCommand::none));
  l.advance_ms(static_cast<uint64_t>(l.p.link_timeout_ms) - 2);
  EXPECT_TRUE(l.cmd.link_alive());
  l.advance_ms(4);
  EXPECT_FALSE(l.cmd.link_alive());
  EXPECT_EQ(l.cmd.stats().link_timeouts, 1u);
  l.deliver(frame(2, l.now - 5000, false, EscapeCommand::none));
  EXPECT_TRUE(l.cmd.link_alive());
}

TEST(DetectorCommands, GarbageBetweenFramesDoesNotHideThem) {
  Link l;
  std::vector<uint8_t> bytes = {0x00, 0xA5, 0x13, 0xFF, 0xA5, 0x5A, 0x02};
  const auto f = frame(1, l.now - 5000, true, EscapeCommand::right);
  bytes.insert(bytes.end(), f.begin(), f.end());
  l.deliver(bytes);
  EXPECT_TRUE(l.cmd.demand().active);
  EXPECT_GT(l.cmd.link_stats().framing.garbage_bytes, 0u);
}

}  // namespace

// received(): every result that asked for an escape, with the link's verdict
// on it, for the FC's escape decision report. Results asking for nothing are
// not kept.
TEST(DetectorCommands, EveryEscapeResultIsKeptWithWhatTheLinkMadeOfIt) {
  using protocols::EscapeDecision;
  Link l;
  l.deliver(frame(1, l.now - 5000, false, EscapeCommand::none));       // nothing asked: not kept
  l.deliver(frame(2, l.now - 5000, true, EscapeCommand::up));          // starts the demand
  l.deliver(frame(3, l.now - 5000, true, EscapeCommand::up));          // confirms it
  l.deliver(frame(4, l.now - 5000, true, EscapeCommand::left));        // the demand keeps "up"
  l.deliver(frame(4, l.now - 5000, true, EscapeCommand::up));          // duplicate
  l.deliver(frame(3, l.now - 5000, true, EscapeCommand::up));          // out of order
  l.deliver(frame(5, l.now - 400000, true, EscapeCommand::up));        // 400 ms late
  l.deliver(frame(6, l.now - 5000, false, EscapeCommand::right));      // direction without the flag
  l.deliver(frame(7, l.now - 5000, true, EscapeCommand::none));        // the flag without a direction
  struct Want { uint32_t seq; EscapeCommand c; EscapeDecision d; };
  const Want want[] = {{2, EscapeCommand::up, EscapeDecision::accepted},
                       {3, EscapeCommand::up, EscapeDecision::accepted},
                       {4, EscapeCommand::left, EscapeDecision::ignored_other_direction},
                       {4, EscapeCommand::up, EscapeDecision::ignored_duplicate},
                       {3, EscapeCommand::up, EscapeDecision::ignored_stale_seq},
                       {5, EscapeCommand::up, EscapeDecision::ignored_stale_age},
                       {6, EscapeCommand::right, EscapeDecision::ignored_inconsistent},
                       {7, EscapeCommand::none, EscapeDecision::ignored_inconsistent}};
  ASSERT_EQ(l.cmd.received_count(), std::size(want));
  for (size_t i = 0; i < std::size(want); ++i) {
    const auto& r = l.cmd.received()[i];
    EXPECT_EQ(r.seq, want[i].seq) << i;
    EXPECT_EQ(r.command, want[i].c) << i;
    EXPECT_EQ(r.link_decision, want[i].d) << i << ": " << protocols::to_string(r.link_decision);
    EXPECT_EQ(r.received_us, l.now) << i;
    EXPECT_EQ(r.arrival, i + 1) << "one result (seq 1) arrived before the first kept";
  }
  // The demand remembers the latest result in its own direction (seq 3, not the turn at 4).
  EXPECT_EQ(l.cmd.demand().command, EscapeCommand::up);
  EXPECT_EQ(l.cmd.demand().seq, 3u);
  EXPECT_EQ(l.cmd.demand().capture_time_us, l.now - 5000);
  l.cmd.clear_received();
  EXPECT_EQ(l.cmd.received_count(), 0u);
}

TEST(DetectorCommands, MoreEscapeResultsThanTheListHoldsAreCounted) {
  Link l;
  for (uint32_t s = 1; s <= DetectorCommands::kMaxReceived + 3; ++s)
    l.deliver(frame(s, l.now - 5000, true, EscapeCommand::down));
  EXPECT_EQ(l.cmd.received_count(), DetectorCommands::kMaxReceived);
  EXPECT_EQ(l.cmd.stats().received_overflows, 3u);
  EXPECT_EQ(l.cmd.stats().accepted, DetectorCommands::kMaxReceived + 3) << "the list changes no decision";
}

namespace {

// A USART that has received nothing readable, only line-status errors.
class FlaggedUart final : public hal::Uart {
 public:
  size_t write(const uint8_t*, size_t) override { return 0; }
  size_t read(uint8_t*, size_t) override { return 0; }
  size_t tx_free() const override { return 0; }
  uint32_t baud() const override { return 115200; }
  hal::Status state() const override { return hal::Status::ok; }
  hal::UartStats stats() const override { return s; }
  hal::UartStats s;
};

}  // namespace

TEST(DetectorCommands, TheUsartsFramingAndParityErrorsCountAsLinkFramingErrors) {
  Link l;
  FlaggedUart uart;
  uart.s.framing_errors = 3;
  uart.s.parity_errors = 1;
  uart.s.noise_errors = 5;
  uart.s.rx_overruns = 2;
  l.cmd.poll(uart, l.now);
  EXPECT_EQ(l.cmd.framing_errors(), 4u) << "the bytes the driver discarded";
  EXPECT_EQ(l.cmd.crc_errors(), 0u);
  EXPECT_EQ(l.cmd.stats().uart_framing_errors, 3u);
  EXPECT_EQ(l.cmd.stats().uart_parity_errors, 1u);
  EXPECT_EQ(l.cmd.stats().uart_noise_errors, 5u) << "noisy bytes were delivered: the CRC judges them";
  EXPECT_EQ(l.cmd.stats().rx_overruns, 2u);
}
