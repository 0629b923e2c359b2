// The line-status flags a delivered character carries (Delivery::line_flags):
// framing error exactly on the characters whose stop bit the mismatched
// receiver sampled low, noise exactly on those a bit error or burst changed,
// parity error on those with an odd number of flipped bits under parity
// framing; and the counts say as much.
#include <gtest/gtest.h>

#include <bit>
#include <vector>

#include "protocols/lockstep.hpp"
#include "rig/links/line_model.hpp"
#include "rig/links/random.hpp"

namespace rig::links {
namespace {

namespace ls = protocols::lockstep;

struct LineRun {
  std::vector<uint8_t> sent;
  std::vector<Delivery> delivered;
  FaultCounts counts;
};

LineRun run(const LineConfig& line_config, const FaultConfig& faults, size_t writes = 2'000) {
  LineModel line(line_config, faults, 11);
  Random payload(5);
  LineRun r;
  for (size_t w = 0; w < writes; ++w) {
    std::vector<uint8_t> bytes(20);
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(payload.below(256) & line_config.framing.data_mask());
    r.sent.insert(r.sent.end(), bytes.begin(), bytes.end());
    line.send(w * 3'000'000, bytes);
  }
  r.delivered = line.take_due(~TimeNs{0});
  r.counts = line.counts();
  return r;
}

uint64_t flagged(const std::vector<Delivery>& d, uint8_t flag) {
  uint64_t n = 0;
  for (const Delivery& x : d) n += (x.line_flags & flag) != 0;
  return n;
}

TEST(LineStatus, ACleanLineFlagsNothing) {
  const LineRun r = run({}, {});
  EXPECT_EQ(flagged(r.delivered, ls::kLineFlagsMask), 0u);
}

TEST(LineStatus, BaudMismatchFlagsEveryFramingErrorItCounts) {
  FaultConfig f;
  f.baud_mismatch_pct = -8.0;
  const LineRun r = run({}, f);
  ASSERT_GT(r.counts.framing_errors, 0u);
  EXPECT_EQ(flagged(r.delivered, ls::kLineFramingError), r.counts.framing_errors);
  for (const Delivery& d : r.delivered) {
    if (d.line_flags & ls::kLineFramingError) {
      EXPECT_EQ(d.value, 0) << "delivered as NUL by default";
    }
  }
  EXPECT_EQ(flagged(r.delivered, ls::kLineNoise), 0u) << "a mismatch alone is not noise";

  f.on_framing_error = FramingErrorAction::drop;
  const LineRun dropped = run({}, f);
  EXPECT_EQ(flagged(dropped.delivered, ls::kLineFramingError), 0u) << "a dropped character carries nothing";
}

TEST(LineStatus, BitErrorsAndBurstsFlagNoiseOnTheCharactersTheyChanged) {
  FaultConfig f;
  f.bit_error_rate = 0.01;
  const LineRun r = run({}, f);
  ASSERT_EQ(r.delivered.size(), r.sent.size());
  for (size_t i = 0; i < r.sent.size(); ++i)
    EXPECT_EQ((r.delivered[i].line_flags & ls::kLineNoise) != 0, r.delivered[i].value != r.sent[i]) << i;
  EXPECT_EQ(r.counts.noise_flags, r.counts.chars_bit_errored);
  EXPECT_EQ(flagged(r.delivered, ls::kLineParityError), 0u) << "8N1 has no parity bit";

  FaultConfig burst;
  burst.burst_rate = 0.001;
  const LineRun b = run({}, burst);
  ASSERT_GT(b.counts.burst_chars, 0u);
  EXPECT_EQ(b.counts.noise_flags, b.counts.burst_chars);
}

TEST(LineStatus, WithParityAnOddNumberOfFlipsIsAParityError) {
  LineConfig line;
  line.framing.parity = Parity::even;
  FaultConfig f;
  f.bit_error_rate = 0.05;
  const LineRun r = run(line, f);
  ASSERT_EQ(r.delivered.size(), r.sent.size());
  uint64_t odd = 0;
  for (size_t i = 0; i < r.sent.size(); ++i) {
    const bool is_odd = (std::popcount(static_cast<unsigned>(r.delivered[i].value ^ r.sent[i])) & 1) != 0;
    odd += is_odd;
    EXPECT_EQ((r.delivered[i].line_flags & ls::kLineParityError) != 0, is_odd) << i;
  }
  EXPECT_GT(odd, 0u);
  EXPECT_EQ(r.counts.parity_errors, odd);
}

TEST(LineStatus, AMismatchedReceiverChecksParityToo) {
  LineConfig line;
  line.framing.parity = Parity::odd;
  FaultConfig within, beyond;
  within.baud_mismatch_pct = 2.0;
  EXPECT_EQ(run(line, within, 200).counts.parity_errors, 0u);
  beyond.baud_mismatch_pct = 9.0;  // fast: data and parity sampled early, in the wrong bits
  beyond.on_framing_error = FramingErrorAction::deliver_as_sampled;
  EXPECT_GT(run(line, beyond, 200).counts.parity_errors, 0u);
}

}  // namespace
}  // namespace rig::links
