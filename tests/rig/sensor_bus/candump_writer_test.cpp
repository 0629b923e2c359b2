// The candump -L log of the sensor bus: every frame both ways, in simulated
// time, in lines protocols' parser and can-utils' log2long both read back.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "protocols/candump_log.hpp"
#include "test_targets.hpp"

namespace rig::sensor_bus {
namespace {

using namespace testing;
using protocols::SensorBusId;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct LoggedRig {
  std::ostringstream text;
  CandumpWriter log{text, "vcan0"};
  FrameQueue bus;
  SensorBusServer server{bus, &log};
  RegisterTarget imu{0x68};
  LoggedRig() { EXPECT_TRUE(server.i2c_bus(SensorBusId::i2c1).attach(imu)); }
};

TEST(CandumpWriter, WritesTheCanUtilsLineFormat) {
  std::ostringstream text;
  CandumpWriter log(text, "vcan0");
  protocols::CanFrame f;
  f.id = 0x01010700;
  f.extended = true;
  f.dlc = 3;
  f.data[0] = 0xDE;
  f.data[1] = 0xAD;
  f.data[2] = 0x01;
  EXPECT_TRUE(log.write(f, 12'000'345));
  protocols::CanFrame bad;
  bad.dlc = 9;
  EXPECT_FALSE(log.write(bad, 0));
  // Seconds are zero-padded to ten digits, as candump -L prints them.
  EXPECT_EQ(text.str(), "(0000000012.000345) vcan0 01010700#DEAD01\n");
  EXPECT_EQ(log.frames_refused(), 1u);
  EXPECT_THROW(CandumpWriter(text, "has space"), std::invalid_argument);
  EXPECT_THROW(CandumpWriter(text, ""), std::invalid_argument);
}

TEST(CandumpWriter, LogsRequestAndResponseFramesThatParseBack) {
  LoggedRig rig;
  ASSERT_TRUE(transact(rig.server, rig.bus, i2c_read(7, 0x68, 0x3B, 14), 1'500'250));
  rig.server.receive(protocols::CanFrame{0x123, false, false, 2, {0xAB, 0xCD}}, 1'600'000);
  const std::vector<std::string> lines = lines_of(rig.text.str());
  // 1 request frame, 3 response frames (14 bytes), 1 foreign frame.
  ASSERT_EQ(lines.size(), 5u);
  // op i2c_transfer, bus i2c1, 0x68, tx_len 1, rx_len 14, register 0x3B.
  EXPECT_EQ(lines[0], "(0000000001.500250) vcan0 01010700#011168010E3B0000");
  std::vector<protocols::CandumpRecord> records;
  for (const std::string& line : lines) {
    protocols::CandumpRecord rec;
    const protocols::CandumpParse p = protocols::parse_candump_line(line.data(), line.size(), rec);
    ASSERT_EQ(p.error, protocols::CandumpError::ok) << line << " at " << p.offset;
    EXPECT_STREQ(rec.iface, "vcan0");
    records.push_back(rec);
  }
  EXPECT_EQ(records[0].time_us, 1'500'250u);
  for (size_t i = 1; i <= 3; ++i) {
    EXPECT_EQ(records[i].time_us, 1'500'250u);
    EXPECT_EQ(records[i].frame, rig.bus.frames[i - 1].frame) << "response frame " << i;
  }
  EXPECT_EQ(records[4].frame.id, 0x123u);
  EXPECT_FALSE(records[4].frame.extended);
}

TEST(CandumpWriter, CanUtilsLog2longReadsTheLog) {
  LoggedRig rig;
  ASSERT_TRUE(transact(rig.server, rig.bus, i2c_read(1, 0x68, 0x00, 4), 42));
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("rig_sensor_bus_candump_" + std::to_string(::getpid()) + ".log");
  {
    std::ofstream file(path);
    file << rig.text.str();
  }
  // log2long is can-utils' reader of candump -L files (no CAN interface needed).
  const std::string command = "log2long < '" + path.string() + "' 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr) << "cannot run log2long (can-utils)";
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  const int status = ::pclose(pipe);
  std::filesystem::remove(path);
  ASSERT_EQ(status, 0) << "log2long failed (is can-utils installed?):\n" << out;
  const std::vector<std::string> lines = lines_of(out);
  ASSERT_EQ(lines.size(), 3u) << out;  // the request frame and two response frames
  EXPECT_NE(lines[0].find("01010100"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("[8]"), std::string::npos) << lines[0];
  EXPECT_NE(lines[2].find("02010101"), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("[1]"), std::string::npos) << lines[2];
}

}  // namespace
}  // namespace rig::sensor_bus
