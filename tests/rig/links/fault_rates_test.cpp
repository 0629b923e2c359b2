// Each fault kind, alone, over a long run with a fixed seed: it strikes at
// about its configured rate (two-sided bounds of five standard deviations),
// is counted, and does to the bytes what its count says.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include "rig/links/line_model.hpp"
#include "rig/links/random.hpp"

namespace rig::links {
namespace {

constexpr size_t kWrites = 20'000;
constexpr size_t kWriteBytes = 20;
constexpr TimeNs kWritePeriodNs = 2'000'000;  // 20 bytes take 1.74 ms at 115200

struct RunResult {
  std::vector<uint8_t> sent;
  std::vector<Delivery> delivered;
  FaultCounts counts;
};

RunResult run(const FaultConfig& faults, uint64_t seed = 7) {
  LineModel line({}, faults, seed);
  Random payload(99);
  RunResult r;
  for (size_t w = 0; w < kWrites; ++w) {
    std::vector<uint8_t> bytes(kWriteBytes);
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(payload.below(256));
    r.sent.insert(r.sent.end(), bytes.begin(), bytes.end());
    line.send(w * kWritePeriodNs, bytes);
    const std::vector<Delivery> due = line.take_due(w * kWritePeriodNs);
    r.delivered.insert(r.delivered.end(), due.begin(), due.end());
  }
  const std::vector<Delivery> rest = line.take_due(~TimeNs{0});
  r.delivered.insert(r.delivered.end(), rest.begin(), rest.end());
  r.counts = line.counts();
  return r;
}

// count of n Bernoulli(p) trials, within five standard deviations of n p.
void expect_binomial(uint64_t count, double n, double p, const char* what) {
  const double mean = n * p;
  const double sd = std::sqrt(n * p * (1.0 - p));
  EXPECT_NEAR(static_cast<double>(count), mean, 5.0 * sd) << what;
  EXPECT_GT(count, 0u) << what;
}

std::vector<uint8_t> values(const std::vector<Delivery>& delivered) {
  std::vector<uint8_t> v;
  for (const Delivery& d : delivered) v.push_back(d.value);
  return v;
}

TEST(FaultRates, ACleanLinePassesEveryByteUntouchedAndCountsNoFault) {
  const RunResult r = run({});
  EXPECT_EQ(values(r.delivered), r.sent);
  EXPECT_EQ(r.counts.chars_sent, kWrites * kWriteBytes);
  EXPECT_EQ(r.counts.chars_delivered, kWrites * kWriteBytes);
  EXPECT_EQ(format_fault_list(r.counts), "-");
}

TEST(FaultRates, ABitErrorRateOfZeroPassesBytesUntouched) {
  FaultConfig f;
  f.bit_error_rate = 0.0;
  const RunResult r = run(f);
  EXPECT_EQ(values(r.delivered), r.sent);
  EXPECT_EQ(r.counts.bits_flipped, 0u);
}

TEST(FaultRates, BitErrorsStrikeAtTheBitErrorRateAndEachFlipIsCounted) {
  FaultConfig f;
  f.bit_error_rate = 1e-3;
  const RunResult r = run(f);
  expect_binomial(r.counts.bits_flipped, 8.0 * r.sent.size(), f.bit_error_rate, "bits_flipped");
  ASSERT_EQ(r.delivered.size(), r.sent.size());
  uint64_t differing_bits = 0, differing_chars = 0;
  for (size_t i = 0; i < r.sent.size(); ++i) {
    const unsigned flips = std::popcount(static_cast<unsigned>(r.sent[i] ^ r.delivered[i].value));
    differing_bits += flips;
    differing_chars += flips > 0;
  }
  EXPECT_EQ(differing_bits, r.counts.bits_flipped);
  EXPECT_EQ(differing_chars, r.counts.chars_bit_errored);
}

TEST(FaultRates, DropsStrikeAtTheirProbabilityAndTheRestArriveInOrder) {
  FaultConfig f;
  f.byte_drop_rate = 0.01;
  const RunResult r = run(f);
  expect_binomial(r.counts.chars_dropped, static_cast<double>(r.sent.size()), f.byte_drop_rate,
                  "chars_dropped");
  EXPECT_EQ(r.delivered.size() + r.counts.chars_dropped, r.sent.size());
  // What arrives is the sent stream with characters left out.
  const std::vector<uint8_t> got = values(r.delivered);
  size_t j = 0;
  for (size_t i = 0; i < r.sent.size() && j < got.size(); ++i)
    if (r.sent[i] == got[j]) ++j;
  EXPECT_EQ(j, got.size());
}

TEST(FaultRates, GarbageIsInsertedAtItsProbabilityAndTakesWireTime) {
  FaultConfig f;
  f.garbage_rate = 0.02;
  const RunResult r = run(f);
  expect_binomial(r.counts.garbage_chars, static_cast<double>(r.sent.size()),
                  f.garbage_rate, "garbage_chars");
  EXPECT_EQ(r.delivered.size(), r.sent.size() + r.counts.garbage_chars);
  EXPECT_EQ(r.counts.chars_on_wire, r.delivered.size());
  for (size_t i = 1; i < r.delivered.size(); ++i)
    ASSERT_GE(r.delivered[i].at_ns - r.delivered[i - 1].at_ns, 86'805u) << "at " << i;
}

TEST(FaultRates, BurstsStartAtTheirProbabilityAndCorruptTheirLength) {
  FaultConfig f;
  f.burst_rate = 1e-3;
  f.burst_length_bytes = 16;
  const RunResult r = run(f);
  // Bursts start only outside a burst: n (1 - L b / (1 + L b)) characters are candidates.
  const double n = static_cast<double>(r.sent.size());
  const double candidates = n / (1.0 + f.burst_length_bytes * f.burst_rate);
  expect_binomial(r.counts.bursts, candidates, f.burst_rate, "bursts");
  EXPECT_LE(r.counts.burst_chars, r.counts.bursts * f.burst_length_bytes);
  EXPECT_GT(r.counts.burst_chars, (r.counts.bursts - 1) * f.burst_length_bytes);
  ASSERT_EQ(r.delivered.size(), r.sent.size());
  uint64_t corrupted = 0;
  for (size_t i = 0; i < r.sent.size(); ++i) corrupted += r.sent[i] != r.delivered[i].value;
  EXPECT_EQ(corrupted, r.counts.burst_chars) << "every burst character is changed (non-zero XOR)";
}

TEST(FaultRates, WritesAreDuplicatedAtTheirProbabilityBackToBack) {
  FaultConfig f;
  f.duplicate_rate = 0.05;
  const RunResult r = run(f);
  expect_binomial(r.counts.writes_duplicated, kWrites, f.duplicate_rate,
                  "writes_duplicated");
  EXPECT_EQ(r.counts.chars_duplicated, r.counts.writes_duplicated * kWriteBytes);
  EXPECT_EQ(r.delivered.size(), r.sent.size() + r.counts.chars_duplicated);
}

TEST(FaultRates, JitterDelaysWritesWithinItsBoundAndNeverReorders) {
  FaultConfig f;
  f.jitter_max_ns = 50'000;
  f.extra_latency_ns = 10'000;
  const RunResult clean = run({});
  const RunResult r = run(f);
  ASSERT_EQ(r.delivered.size(), clean.delivered.size());
  EXPECT_EQ(values(r.delivered), r.sent);
  double total_delay_ns = 0;
  for (size_t i = 0; i < r.delivered.size(); ++i) {
    const TimeNs delay = r.delivered[i].at_ns - clean.delivered[i].at_ns;
    ASSERT_GE(delay, f.extra_latency_ns) << "at " << i;
    ASSERT_LE(delay, f.extra_latency_ns + f.jitter_max_ns) << "at " << i;
    if (i > 0) {
      ASSERT_GE(r.delivered[i].at_ns, r.delivered[i - 1].at_ns);
    }
    total_delay_ns += static_cast<double>(delay - f.extra_latency_ns);
  }
  // Uniform [0, 50 us] per write, writes spaced beyond it: mean 25 us.
  EXPECT_NEAR(total_delay_ns / r.delivered.size(), 25'000.0, 1'000.0);
  EXPECT_GE(r.counts.writes_jittered, kWrites - 5);
}

TEST(FaultRates, RandomDisconnectsComeAtTheirRateAndLoseWhatFallsInThem) {
  FaultConfig f;
  f.outage_rate_hz = 10.0;
  f.outage_duration_ns = 5'000'000;
  const RunResult r = run(f);
  const double span_s = kWrites * kWritePeriodNs / 1e9;  // 40 s
  // Gaps (mean 100 ms) run from the end of one outage to the next.
  const double expected = span_s / (0.1 + 0.005);
  EXPECT_NEAR(static_cast<double>(r.counts.outages), expected, 5.0 * std::sqrt(expected));
  const double lost_fraction = static_cast<double>(r.counts.chars_lost_in_outage) / r.sent.size();
  EXPECT_NEAR(lost_fraction, 0.005 / 0.105, 0.01);
  EXPECT_EQ(r.delivered.size() + r.counts.chars_lost_in_outage, r.sent.size());
}

TEST(FaultRates, AScheduledDisconnectDeliversNothingInItsWindow) {
  FaultConfig f;
  f.outage_windows.push_back({10'000'000, 20'000'000, OutageKind::disconnect});
  const RunResult r = run(f);
  EXPECT_EQ(r.counts.outages, 1u);
  EXPECT_GT(r.counts.chars_lost_in_outage, 0u);
  for (const Delivery& d : r.delivered)
    ASSERT_FALSE(d.at_ns >= 10'000'000 && d.at_ns < 30'000'000) << d.at_ns;
  // About 20 ms of a link 87 % busy at 11520 characters per second.
  EXPECT_NEAR(static_cast<double>(r.counts.chars_lost_in_outage), 0.020 * 10'000, 10.0);
}

TEST(FaultRates, AStallHoldsEverythingAndReleasesItWhenItEnds) {
  FaultConfig f;
  f.outage_windows.push_back({10'000'000, 20'000'000, OutageKind::stall});
  const RunResult r = run(f);
  EXPECT_EQ(values(r.delivered), r.sent) << "a stall loses nothing";
  EXPECT_GT(r.counts.chars_held_by_stall, 150u);
  size_t at_release = 0;
  for (const Delivery& d : r.delivered) {
    ASSERT_FALSE(d.at_ns >= 10'000'000 && d.at_ns < 30'000'000) << d.at_ns;
    at_release += d.at_ns == 30'000'000;
  }
  EXPECT_EQ(at_release, r.counts.chars_held_by_stall);
}

TEST(FaultRates, ARandomStallLosesNothing) {
  FaultConfig f;
  f.outage_rate_hz = 5.0;
  f.outage_duration_ns = 2'000'000;
  f.outage_kind = OutageKind::stall;
  const RunResult r = run(f);
  EXPECT_EQ(values(r.delivered), r.sent);
  const double expected = 40.0 / (0.2 + 0.002);
  EXPECT_NEAR(static_cast<double>(r.counts.outages), expected, 5.0 * std::sqrt(expected));
  EXPECT_GT(r.counts.chars_held_by_stall, 0u);
}

TEST(FaultRates, ABaudMismatchBeyondTheToleranceGivesFramingErrorsWithinItNone) {
  FaultConfig within;
  within.baud_mismatch_pct = 3.0;
  const RunResult ok = run(within);
  EXPECT_EQ(values(ok.delivered), ok.sent);
  EXPECT_EQ(ok.counts.framing_errors, 0u);

  FaultConfig beyond;
  beyond.baud_mismatch_pct = -8.0;  // receiver 8 % slow: stop sample lands in the next start bit
  const RunResult bad = run(beyond);
  EXPECT_GT(bad.counts.framing_errors, bad.sent.size() / 4);
  EXPECT_GT(bad.counts.chars_garbled_by_mismatch, bad.sent.size() / 4);
  const std::vector<uint8_t> got = values(bad.delivered);
  EXPECT_GE(static_cast<uint64_t>(std::count(got.begin(), got.end(), 0)),
            bad.counts.framing_errors)
      << "framing errors read as NUL, as Linux raw mode passes them";
}

}  // namespace
}  // namespace rig::links
