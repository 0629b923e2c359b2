// The same scenario and seed give the same bytes, times and log; another
// seed gives another outcome; fault kinds draw from independent streams.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "rig/links/link.hpp"
#include "rig/links/random.hpp"

namespace rig::links {
namespace {

LinkConfig every_fault(uint64_t seed) {
  LinkConfig c;
  c.name = "detector_fc";
  c.end_a = "detector";
  c.end_b = "fc";
  c.seed = seed;
  c.line.latency_ns = 20'000;
  FaultConfig& f = c.a_to_b;
  f.bit_error_rate = 1e-4;
  f.byte_drop_rate = 1e-3;
  f.garbage_rate = 1e-3;
  f.burst_rate = 1e-4;
  f.duplicate_rate = 0.01;
  f.jitter_max_ns = 30'000;
  f.outage_rate_hz = 2.0;
  f.outage_duration_ns = 3'000'000;
  c.b_to_a = f;
  c.b_to_a.baud_mismatch_pct = 1.5;
  c.b_to_a.outage_kind = OutageKind::stall;
  return c;
}

struct Outcome {
  std::string log;
  std::vector<Delivery> to_fc, to_detector;
};

Outcome drive(const LinkConfig& config) {
  std::ostringstream log;
  Link link(config, &log);
  Random payload(5);
  Outcome out;
  const TimeNs quantum_ns = 1'000'000;
  for (TimeNs q = 0; q < 3000; ++q) {
    const TimeNs t = q * quantum_ns;
    if (q % 33 == 0) {
      std::vector<uint8_t> frame(37);
      for (uint8_t& b : frame) b = static_cast<uint8_t>(payload.below(256));
      link.send(Direction::a_to_b, t, frame);
    }
    if (q % 10 == 0) {
      std::vector<uint8_t> telemetry(12);
      for (uint8_t& b : telemetry) b = static_cast<uint8_t>(payload.below(256));
      link.send(Direction::b_to_a, t, telemetry);
    }
    for (const Delivery& d : link.take_due(Direction::a_to_b, t + quantum_ns)) out.to_fc.push_back(d);
    for (const Delivery& d : link.take_due(Direction::b_to_a, t + quantum_ns))
      out.to_detector.push_back(d);
  }
  out.log = log.str();
  return out;
}

TEST(Determinism, TheSameSeedGivesByteIdenticalLogsAndDeliveries) {
  const Outcome first = drive(every_fault(42));
  const Outcome second = drive(every_fault(42));
  EXPECT_EQ(first.log, second.log);
  EXPECT_EQ(first.to_fc, second.to_fc);
  EXPECT_EQ(first.to_detector, second.to_detector);
  EXPECT_GT(first.log.size(), 10'000u);
  EXPECT_NE(first.log.find("faults=bits_flipped"), std::string::npos) << "faults did strike";
}

TEST(Determinism, ADifferentSeedGivesADifferentOutcome) {
  const Outcome a = drive(every_fault(42));
  const Outcome b = drive(every_fault(43));
  EXPECT_NE(a.log, b.log);
  EXPECT_NE(a.to_fc, b.to_fc);
}

TEST(Determinism, TheTwoDirectionsDrawFromDifferentStreams) {
  LinkConfig c;
  c.a_to_b.bit_error_rate = 0.01;
  c.b_to_a.bit_error_rate = 0.01;
  Link link(c);
  const std::vector<uint8_t> zeros(2000, 0);
  link.send(Direction::a_to_b, 0, zeros);
  link.send(Direction::b_to_a, 0, zeros);
  EXPECT_NE(link.take_due(Direction::a_to_b, kNsPerSecond),
            link.take_due(Direction::b_to_a, kNsPerSecond));
}

TEST(Determinism, SwitchingOnJitterDoesNotMoveTheBitErrors) {
  FaultConfig bits_only;
  bits_only.bit_error_rate = 0.01;
  FaultConfig with_jitter = bits_only;
  with_jitter.jitter_max_ns = 100'000;
  LineModel a({}, bits_only, 3), b({}, with_jitter, 3);
  const std::vector<uint8_t> zeros(37, 0);
  for (TimeNs t = 0; t < 100; ++t) {
    a.send(t * 10'000'000, zeros);
    b.send(t * 10'000'000, zeros);
  }
  std::vector<uint8_t> va, vb;
  for (const Delivery& d : a.take_due(10 * kNsPerSecond)) va.push_back(d.value);
  for (const Delivery& d : b.take_due(10 * kNsPerSecond)) vb.push_back(d.value);
  EXPECT_EQ(va, vb);
  EXPECT_GT(a.counts().bits_flipped, 0u);
}

TEST(Random, IsTheSameSequenceForTheSameSeedAndDiffersAcrossStreams) {
  Random a(1), b(1), c(derive_seed(1, 2));
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, c.next_u64());
  }
  Random d(9);
  double sum = 0;
  for (int i = 0; i < 100'000; ++i) sum += d.uniform01();
  EXPECT_NEAR(sum / 100'000, 0.5, 0.005);
}

}  // namespace
}  // namespace rig::links
