#include "protocols/candump_log.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "golden_vectors.hpp"

namespace {

using namespace protocols;

CanFrame make(uint32_t id, bool extended, bool remote, std::vector<uint8_t> data, uint8_t dlc) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.remote = remote;
  f.dlc = dlc;
  for (size_t i = 0; i < data.size(); ++i) f.data[i] = data[i];
  return f;
}

std::string format(const CanFrame& f, uint64_t t_us, const char* iface = "vcan0") {
  char line[kCandumpMaxLineBytes];
  const size_t n = format_candump_line(f, t_us, iface, line, sizeof line);
  return std::string(line, n);
}

CandumpParse parse(const std::string& s, CandumpRecord& r) { return parse_candump_line(s.data(), s.size(), r); }

TEST(CandumpLog, FormatsTheCanUtilsExamples) {
  EXPECT_EQ(format(make(0x123, false, false, {0xDE, 0xAD, 0xBE, 0xEF}, 4), 1700000000123456ull),
            "(1700000000.123456) vcan0 123#DEADBEEF");
  EXPECT_EQ(format(make(0x01010700, true, false, {0x01, 0x11}, 2), 5, "can1"),
            "(0000000000.000005) can1 01010700#0111");
  EXPECT_EQ(format(make(0x7FF, false, true, {}, 0), 0), "(0000000000.000000) vcan0 7FF#R");
  EXPECT_EQ(format(make(0x1, false, true, {}, 4), 0), "(0000000000.000000) vcan0 001#R4");
  EXPECT_EQ(format(make(0x1FFFFFFF, true, false, {}, 0), 99000000000000ull),
            "(0099000000.000000) vcan0 1FFFFFFF#");
  EXPECT_EQ(format(make(0x2, false, false, {}, 0), 12345678901000007ull),
            "(12345678901.000007) vcan0 002#");
}

TEST(CandumpLog, FormatRefusesBadInputAndShortBuffers) {
  char line[kCandumpMaxLineBytes];
  const CanFrame f = make(0x123, false, false, {1, 2}, 2);
  const std::string expected = "(0000000001.000000) vcan0 123#0102";
  EXPECT_EQ(format_candump_line(f, 1000000, "vcan0", line, expected.size()), 0u) << "no room for the NUL";
  EXPECT_EQ(format_candump_line(f, 1000000, "vcan0", line, expected.size() + 1), expected.size());
  EXPECT_EQ(std::string(line), expected);
  EXPECT_EQ(format_candump_line(f, 0, "", line, sizeof line), 0u);
  EXPECT_EQ(format_candump_line(f, 0, "has space", line, sizeof line), 0u);
  EXPECT_EQ(format_candump_line(f, 0, "a_very_long_name", line, sizeof line), 0u);  // 16 chars
  EXPECT_EQ(format_candump_line(make(0x800, false, false, {}, 0), 0, "vcan0", line, sizeof line), 0u);
  EXPECT_EQ(format_candump_line(f, 0, "vcan0", nullptr, 0), 0u);
  // The longest line fits the declared maximum.
  const CanFrame longest = make(0x1FFFFFFF, true, false, {1, 2, 3, 4, 5, 6, 7, 8}, 8);
  EXPECT_GT(format_candump_line(longest, UINT64_MAX, "fifteen_chars_x", line, sizeof line), 0u);
}

TEST(CandumpLog, ParsesWhatItFormats) {
  const std::vector<CanFrame> frames = {
      make(0x000, false, false, {}, 0), make(0x7FF, false, false, {0xFF}, 1),
      make(0x123, false, true, {}, 8),  make(0x01010700, true, false, {1, 2, 3, 4, 5, 6, 7, 8}, 8),
      make(0x0, true, true, {}, 0),
  };
  uint64_t t = 1700000000000000ull;
  for (const auto& f : frames) {
    const std::string line = format(f, t, "can0");
    CandumpRecord r;
    const auto p = parse(line + "\n", r);
    ASSERT_EQ(p.error, CandumpError::ok) << line << " offset " << p.offset;
    EXPECT_TRUE(r.frame == f) << line;
    EXPECT_EQ(r.time_us, t);
    EXPECT_STREQ(r.iface, "can0");
    t += 123457;
  }
}

TEST(CandumpLog, GoldenSensorBusLogParsesAndReformatsIdentically) {
  const auto vectors = golden::load_candump("sensor_bus.candump");
  size_t lines = 0;
  for (const auto& [name, group] : vectors) {
    for (const auto& line : group) {
      CandumpRecord r;
      const auto p = parse(line, r);
      ASSERT_EQ(p.error, CandumpError::ok) << name << ": " << line << " at " << p.offset;
      EXPECT_EQ(format(r.frame, r.time_us, r.iface), line);
      ++lines;
    }
  }
  EXPECT_EQ(lines, 28u);  // 27 transaction frames and one motor report
}

TEST(CandumpLog, EachParseErrorNamesItsOffset) {
  struct Case {
    const char* line;
    CandumpError error;
    size_t offset;
  };
  const Case cases[] = {
      {"1700000000.000000) vcan0 123#00", CandumpError::bad_timestamp, 0},
      {"(1700000000.00000) vcan0 123#00", CandumpError::bad_timestamp, 17},
      {"(.000000) vcan0 123#00", CandumpError::bad_timestamp, 1},
      {"(1700000000.000000)vcan0 123#00", CandumpError::bad_iface, 19},
      {"(1700000000.000000) vcan0", CandumpError::bad_iface, 25},
      {"(1700000000.000000) sixteen_chars_xx 123#00", CandumpError::bad_iface, 35},
      {"(1700000000.000000) vcan0 12#00", CandumpError::bad_id, 28},
      {"(1700000000.000000) vcan0 12G#00", CandumpError::bad_id, 28},
      {"(1700000000.000000) vcan0 1234#00", CandumpError::bad_id, 30},
      {"(1700000000.000000) vcan0 123456789#00", CandumpError::bad_id, 34},
      {"(1700000000.000000) vcan0 800#00", CandumpError::bad_id, 26},
      {"(1700000000.000000) vcan0 40000000#00", CandumpError::bad_id, 26},
      {"(1700000000.000000) vcan0 20000080#0000000000000000", CandumpError::error_frame, 26},
      {"(1700000000.000000) vcan0 123##1DEADBEEF", CandumpError::fd_frame, 30},
      {"(1700000000.000000) vcan0 123#DEADBEE", CandumpError::bad_data, 36},
      {"(1700000000.000000) vcan0 123#XY", CandumpError::bad_data, 30},
      {"(1700000000.000000) vcan0 123#000102030405060708", CandumpError::bad_data, 46},
      {"(1700000000.000000) vcan0 123#R9", CandumpError::bad_remote_dlc, 31},
      {"(1700000000.000000) vcan0 123#R44", CandumpError::trailing, 32},
      {"(1700000000.000000) vcan0 123#00 T", CandumpError::trailing, 32},
      {"(99999999999999999999.000000) vcan0 123#00", CandumpError::bad_timestamp, 14},
  };
  for (const auto& c : cases) {
    CandumpRecord r;
    r.frame.id = 0x55;
    const auto p = parse(c.line, r);
    EXPECT_EQ(p.error, c.error) << c.line << ": " << to_string(p.error);
    EXPECT_EQ(p.offset, c.offset) << c.line;
    EXPECT_EQ(r.frame.id, 0x55u) << "out unchanged: " << c.line;
  }
}

TEST(CandumpLog, AcceptsCansendSeparatorsLowerCaseAndCrLf) {
  CandumpRecord r;
  ASSERT_EQ(parse("(1.000001) can0 1aB#de.ad.BE.ef\r\n", r).error, CandumpError::ok);
  EXPECT_EQ(r.frame.id, 0x1ABu);
  EXPECT_EQ(r.frame.dlc, 4);
  EXPECT_EQ(r.frame.data[0], 0xDE);
  EXPECT_EQ(r.frame.data[3], 0xEF);
  EXPECT_EQ(r.time_us, 1000001u);
}

// can-utils' own parser (log2long reads candump -L lines the way canplayer
// does) must read every line we write, with the same id, length and bytes.
TEST(CandumpInterop, CanUtilsLog2longReadsOurLines) {
  const std::string dir = ::testing::TempDir();
  const std::string in_path = dir + "/protocols_candump_in.log";
  const std::string out_path = dir + "/protocols_candump_out.txt";
  std::vector<CanFrame> frames;
  for (uint8_t dlc = 0; dlc <= 8; ++dlc) {
    CanFrame s = make(0x100u + dlc, false, false, {}, dlc);
    CanFrame e = make(0x18DA0000u + dlc, true, false, {}, dlc);
    for (uint8_t i = 0; i < dlc; ++i) s.data[i] = e.data[i] = static_cast<uint8_t>(0xA0 + i * 3);
    frames.push_back(s);
    frames.push_back(e);
  }
  frames.push_back(make(0x7FF, false, true, {}, 3));
  {
    std::ofstream log(in_path);
    uint64_t t = 1700000000000000ull;
    for (const auto& f : frames) log << format(f, t += 1000) << "\n";
  }
  const std::string cmd = "log2long < '" + in_path + "' > '" + out_path + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "log2long (can-utils) failed or is not installed: " << cmd;
  std::ifstream out(out_path);
  std::string line;
  size_t i = 0;
  while (std::getline(out, line) && i < frames.size()) {
    std::istringstream fields(line);
    std::string ts, iface, id, dlc;
    fields >> ts >> iface >> id >> dlc;
    const CanFrame& f = frames[i++];
    EXPECT_EQ(std::stoul(id, nullptr, 16), f.id) << line;
    EXPECT_EQ(id.size(), f.extended ? 8u : 3u) << line;
    EXPECT_EQ(dlc, "[" + std::to_string(f.dlc) + "]") << line;
    if (f.remote) {
      EXPECT_NE(line.find("remote request"), std::string::npos) << line;
      continue;
    }
    for (uint8_t k = 0; k < f.dlc; ++k) {
      std::string byte;
      fields >> byte;
      EXPECT_EQ(std::stoul(byte, nullptr, 16), f.data[k]) << line << " byte " << int(k);
    }
  }
  EXPECT_EQ(i, frames.size());
}

}  // namespace
