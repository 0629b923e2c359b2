// Deliveries to lockstep grant runs and back: exact to the microsecond, never early.
#include <gtest/gtest.h>

#include <vector>

#include "rig/links/byte_runs.hpp"

namespace rig::links {
namespace {

TEST(ByteRuns, ABurstBecomesRunsThatReproduceEveryByteTimeRoundedUp) {
  LineModel line({}, {}, 1);
  std::vector<uint8_t> bytes(300, 0x55);
  line.send(ns_from_us(1'000), bytes);
  const std::vector<Delivery> due = line.take_due(kNsPerSecond);
  const std::vector<protocols::lockstep::ByteRun> runs = to_byte_runs(due, 2, char_spacing_ns({}));
  ASSERT_FALSE(runs.empty());
  // Runs carry no sub-microsecond phase: at 115200 baud one lasts about five bytes.
  EXPECT_LE(runs.size() * 4, due.size());
  size_t k = 0;
  for (const protocols::lockstep::ByteRun& run : runs) {
    EXPECT_EQ(run.usart, 2);
    EXPECT_NEAR(run.spacing_ns, 86'806.0, 1'000.0);
    for (uint32_t i = 0; i < run.count; ++i, ++k) {
      const TimeNs at_us = protocols::lockstep::byte_time_us(run, i);
      EXPECT_GE(at_us * kNsPerUs, due[k].at_ns) << "byte " << k << " early";
      EXPECT_LT(at_us * kNsPerUs, due[k].at_ns + kNsPerUs) << "byte " << k;
    }
  }
  EXPECT_EQ(k, due.size());
}

TEST(ByteRuns, AGapStartsANewRun) {
  const std::vector<Delivery> due = {{86'806, 1}, {173'612, 2}, {5'000'000, 3}};
  const auto runs = to_byte_runs(due, 1, 86'806);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].count, 2);
  EXPECT_EQ(runs[0].first_us, 87u);
  EXPECT_EQ(runs[1].first_us, 5'000u);
}

TEST(ByteRuns, AFlaggedByteIsARunOfItsOwn) {
  namespace ls = protocols::lockstep;
  // Back to back at 115200 baud: without the flag one run would hold them all.
  const std::vector<Delivery> due = {{86'806, 1},
                                     {173'612, 2},
                                     {260'418, 3, ls::kLineFramingError},
                                     {347'224, 4, ls::kLineFramingError},
                                     {434'030, 5},
                                     {520'836, 6}};
  const auto runs = to_byte_runs(due, 2, 86'806);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].count, 2);
  EXPECT_EQ(runs[0].line_flags, 0);
  EXPECT_EQ(runs[1].count, 1);
  EXPECT_EQ(runs[1].line_flags, ls::kLineFramingError);
  EXPECT_EQ(runs[1].first_us, 261u);
  EXPECT_EQ(runs[2].count, 1);
  EXPECT_EQ(runs[2].line_flags, ls::kLineFramingError);
  EXPECT_EQ(runs[3].count, 2);
  EXPECT_EQ(runs[3].line_flags, 0);
  EXPECT_EQ(runs[3].first_us, 435u);
}

TEST(ByteRuns, APortsRunIsSentOneCharacterBeforeItsFirstByteIsComplete) {
  protocols::lockstep::ByteRun run;
  run.first_us = 1'000;
  run.count = 3;
  run.spacing_ns = 86'806;
  EXPECT_EQ(sent_ns_of_run(run, {}), 1'000'000u - 86'806u);
  run.first_us = 0;
  EXPECT_EQ(sent_ns_of_run(run, {}), 0u);
  // Sent through the model, the bytes arrive when the port said they were complete.
  LineModel line({}, {}, 1);
  run.first_us = 1'000;
  line.send(sent_ns_of_run(run, {}), std::vector<uint8_t>{1, 2, 3});
  const std::vector<Delivery> due = line.take_due(kNsPerSecond);
  ASSERT_EQ(due.size(), 3u);
  EXPECT_EQ(due[0].at_ns, 1'000'000u);
  EXPECT_NEAR(static_cast<double>(due[2].at_ns), 1e6 + 2 * 86'805.56, 1.0);
}

}  // namespace
}  // namespace rig::links
