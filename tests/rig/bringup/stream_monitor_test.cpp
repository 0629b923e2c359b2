#include "rig/bringup/stream_monitor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "frames.hpp"
#include "rig/telemetry_out/telemetry_csv.hpp"

namespace rig::bringup {
namespace {

using test::append;

TEST(StreamMonitor, CleanDetectorStreamHasOnlyGoodFrames) {
  std::vector<uint8_t> bytes;
  for (uint32_t s = 0; s < 5; ++s) append(bytes, test::result_frame(s));
  append(bytes, test::heartbeat_frame(1000000));
  StreamMonitor m(StreamKind::detector);
  std::vector<Record> out;
  m.feed(bytes.data(), bytes.size(), 0.5, out);
  m.finish(0.6, out);
  ASSERT_EQ(out.size(), 6u);
  EXPECT_EQ(out[3].message, "result");
  EXPECT_EQ(format_line(out[3]).rfind("0.500000 result seq=3 capture_time_us=99999 U=1.500 D=2.250 L=103.000", 0), 0u)
      << format_line(out[3]);
  EXPECT_NE(format_line(out[3]).find("flags=spike escape=right"), std::string::npos) << format_line(out[3]);
  EXPECT_EQ(out[5].message, "heartbeat");
  const auto c = m.counts();
  EXPECT_EQ(c.good, 6u);
  EXPECT_EQ(c.bad, 0u);
  EXPECT_EQ(c.garbage_bytes, 0u);
  EXPECT_EQ(c.bytes, bytes.size());
}

TEST(StreamMonitor, BadCrcAndGarbageAreCounted) {
  std::vector<uint8_t> bytes;
  append(bytes, test::result_frame(1));
  auto bad = test::result_frame(2);
  bad[20] ^= 0x40;  // one payload bit flipped on the line
  append(bytes, bad);
  append(bytes, {0x00, 0xff, 0x13, 0x37});  // noise between frames
  append(bytes, test::result_frame(3));
  StreamMonitor m(StreamKind::detector);
  std::vector<Record> out;
  m.feed(bytes.data(), bytes.size(), 0, out);
  m.finish(0, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NE(format_line(out[1]).find("seq=3"), std::string::npos);
  const auto c = m.counts();
  EXPECT_EQ(c.good, 2u);
  EXPECT_EQ(c.bad, 1u);
  EXPECT_GE(c.garbage_bytes, 4u + bad.size() - 1);
}

TEST(StreamMonitor, ATruncatedFrameAtTheEndIsBad) {
  auto f = test::result_frame(7);
  f.resize(20);
  StreamMonitor m(StreamKind::detector);
  std::vector<Record> out;
  m.feed(f.data(), f.size(), 0, out);
  EXPECT_EQ(m.counts().bad, 0u);  // still waiting for the rest
  m.finish(0, out);
  EXPECT_EQ(m.counts().bad, 1u);
}

TEST(StreamMonitor, PaddedTelemetryPacketsDecodeWithPaddingAsGarbageNotBadFrames) {
  std::vector<uint8_t> bytes;
  for (uint32_t t = 0; t < 3; ++t) append(bytes, test::attitude_packet(100 * t));
  StreamMonitor m(StreamKind::telemetry);
  std::vector<Record> out;
  m.feed(bytes.data(), bytes.size(), 0, out);
  m.finish(0, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NE(format_line(out[2]).find("attitude time_ms=200 roll_cdeg=150 pitch_cdeg=-220 yaw_cdeg=9000"),
            std::string::npos)
      << format_line(out[2]);
  EXPECT_EQ(m.counts().good, 3u);
  EXPECT_EQ(m.counts().bad, 0u);
  EXPECT_EQ(m.counts().garbage_bytes, 3u * (32 - protocols::frame_bytes(protocols::kAttitudePayloadBytes)));
}

TEST(StreamMonitor, ConsoleLinesWithBinaryBytesAreBad) {
  const std::string text = "fc: armed\r\nfc: mode hover\n\x01\x02\xa5 junk\npartial";
  StreamMonitor m(StreamKind::console);
  std::vector<Record> out;
  m.feed(reinterpret_cast<const uint8_t*>(text.data()), text.size(), 0, out);
  m.finish(0, out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(format_line(out[0]), "0.000000 line text=fc: armed");
  EXPECT_EQ(out[2].message, "bad-line");
  EXPECT_EQ(out[3].fields[0].second, "partial");
  EXPECT_EQ(m.counts().good, 3u);
  EXPECT_EQ(m.counts().bad, 1u);
}

TEST(StreamMonitor, CsvHasOneColumnPerFieldAndEmptyCellsWhereAMessageLacksOne) {
  StreamMonitor m(StreamKind::detector);
  std::vector<Record> out;
  auto bytes = test::heartbeat_frame(5);
  m.feed(bytes.data(), bytes.size(), 1.25, out);
  ASSERT_EQ(out.size(), 1u);
  const auto header = m.csv_header();
  EXPECT_EQ(header.rfind("t_s,message,seq,capture_time_us,U,D,L,R,", 0), 0u) << header;
  const auto row = m.csv_row(out[0]);
  EXPECT_EQ(row.rfind("1.250000,heartbeat,,,,,,,,,,,0x0000,,5,30,29,1,0\n", 0), 0u) << row;
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
}

TEST(StreamMonitor, TelemetryCsvIsTheGroundStationsCsv) {
  // The same columns and the same row text as a trial's ground_station.csv,
  // so one reader takes a bench capture and a trial's log alike.
  StreamMonitor m(StreamKind::telemetry);
  std::vector<Record> out;
  const auto bytes = test::attitude_packet(1234);
  m.feed(bytes.data(), bytes.size(), 2.5, out);
  ASSERT_EQ(out.size(), 1u);
  ASSERT_TRUE(out[0].telemetry.has_value());
  EXPECT_EQ(m.csv_header(), telemetry_out::telemetry_csv_header());
  EXPECT_EQ(m.csv_row(out[0]), telemetry_out::telemetry_csv_row(2.5, *out[0].telemetry));
  EXPECT_EQ(m.csv_row(out[0]).rfind("2.500000,attitude,1234,150,-220,9000,", 0), 0u) << m.csv_row(out[0]);
  const auto header = m.csv_header();
  const auto row = m.csv_row(out[0]);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
}

}  // namespace
}  // namespace rig::bringup
