// Baud timing of one direction: serialisation, queueing, latency, windows.
#include <gtest/gtest.h>

#include <vector>

#include "rig/links/line_model.hpp"

namespace rig::links {
namespace {

constexpr double kByteNs115200 = 10.0 * 1e9 / 115200.0;  // 86805.55... ns

std::vector<uint8_t> counting_bytes(size_t n, uint8_t first = 0) {
  std::vector<uint8_t> bytes(n);
  for (size_t i = 0; i < n; ++i) bytes[i] = static_cast<uint8_t>(first + i);
  return bytes;
}

TEST(LineTiming, ThirtySevenBytesAt115200ArriveOneByteTimeApartInOrderNoneEarly) {
  LineModel line({}, {}, 1);
  const std::vector<uint8_t> sent = counting_bytes(37, 0x40);
  line.send(0, sent);
  const std::vector<Delivery> got = line.take_due(ns_from_us(10'000));
  ASSERT_EQ(got.size(), 37u);
  for (size_t k = 0; k < got.size(); ++k) {
    const double ideal_ns = static_cast<double>(k + 1) * kByteNs115200;
    EXPECT_EQ(got[k].value, sent[k]) << "byte " << k;
    EXPECT_GE(static_cast<double>(got[k].at_ns), ideal_ns) << "byte " << k << " early";
    EXPECT_NEAR(static_cast<double>(got[k].at_ns), ideal_ns, 1.0) << "byte " << k;
  }
  EXPECT_NEAR(static_cast<double>(got.back().at_ns), 37 * 86.8e3, 0.5e3);
}

TEST(LineTiming, NothingIsDueBeforeItsStopBitHasLeft) {
  LineModel line({}, {}, 1);
  line.send(0, counting_bytes(3));
  EXPECT_EQ(line.count_due(86'805), 0u);
  EXPECT_EQ(line.count_due(86'806), 1u);
  EXPECT_EQ(line.count_due(2 * 86'806), 2u);
  EXPECT_TRUE(line.take_due(86'805).empty());
  const std::vector<Delivery> first = line.take_due(86'806);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].value, 0u);
  EXPECT_EQ(line.count_due(1'000'000), 2u);
  EXPECT_EQ(line.next_delivery_ns(), TimeNs{173'612});
}

TEST(LineTiming, TwoWritesInARowQueueBehindEachOther) {
  LineModel line({}, {}, 1);
  line.send(0, counting_bytes(10, 0));
  // Written while the first is still on the wire (it needs 868 us).
  line.send(ns_from_us(100), counting_bytes(5, 100));
  const std::vector<Delivery> got = line.take_due(ns_from_us(10'000));
  ASSERT_EQ(got.size(), 15u);
  for (size_t k = 0; k < 15; ++k) {
    EXPECT_EQ(got[k].value, k < 10 ? k : 100 + (k - 10));
    EXPECT_NEAR(static_cast<double>(got[k].at_ns), (k + 1) * kByteNs115200, 1.0) << "byte " << k;
  }
}

TEST(LineTiming, AWriteOnAnIdleWireStartsWhenItIsWritten) {
  LineModel line({}, {}, 1);
  line.send(0, counting_bytes(2));
  line.send(ns_from_us(5'000), counting_bytes(1, 9));
  const std::vector<Delivery> got = line.take_due(ns_from_us(10'000));
  ASSERT_EQ(got.size(), 3u);
  EXPECT_NEAR(static_cast<double>(got[2].at_ns), 5e6 + kByteNs115200, 1.0);
}

TEST(LineTiming, LatencyAndFramingChangeTheDeliveryTime) {
  LineConfig config;
  config.baud = 9600;
  config.framing = {7, Parity::even, 2};  // 1 + 7 + 1 + 2 = 11 bits
  config.latency_ns = 250'000;
  LineModel line(config, {}, 1);
  line.send(1'000'000, std::vector<uint8_t>{0xFF, 0x41});
  const std::vector<Delivery> got = line.take_due(kNsPerSecond);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].value, 0x7F) << "the eighth bit is not sent with 7 data bits";
  EXPECT_EQ(got[1].value, 0x41);
  EXPECT_NEAR(static_cast<double>(got[0].at_ns), 1e6 + 11e9 / 9600 + 250e3, 1.0);
  EXPECT_NEAR(static_cast<double>(got[1].at_ns), 1e6 + 22e9 / 9600 + 250e3, 1.0);
}

TEST(LineTiming, LongBurstsDoNotDriftFromTheExactBitClock) {
  LineModel line({}, {}, 1);
  for (int i = 0; i < 1000; ++i) line.send(0, counting_bytes(100));
  const std::vector<Delivery> got = line.take_due(100 * kNsPerSecond);
  ASSERT_EQ(got.size(), 100'000u);
  EXPECT_NEAR(static_cast<double>(got.back().at_ns), 100'000 * kByteNs115200, 1.0);
}

TEST(LineTiming, UnpacedLineDeliversAtTheWriteTimePlusLatency) {
  LineConfig config;
  config.pace_at_baud = false;
  config.latency_ns = 1'000;
  LineModel line(config, {}, 1);
  line.send(5'000, counting_bytes(4));
  const std::vector<Delivery> got = line.take_due(6'000);
  ASSERT_EQ(got.size(), 4u);
  for (const Delivery& d : got) EXPECT_EQ(d.at_ns, 6'000u);
}

TEST(LineTiming, AWriteDueInAWindowAlreadyTakenIsDeliveredNextAndCountedLate) {
  LineModel line({}, {}, 1);
  EXPECT_TRUE(line.take_due(ns_from_us(1'000)).empty());
  line.send(0, counting_bytes(2));  // would be due at 86.8 us, already past
  const std::vector<Delivery> got = line.take_due(ns_from_us(2'000));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].at_ns, ns_from_us(1'000) + 1);
  EXPECT_EQ(line.counts().chars_late, 2u);
}

}  // namespace
}  // namespace rig::links
