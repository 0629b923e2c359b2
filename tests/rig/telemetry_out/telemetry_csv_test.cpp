// ground_station.csv's format: one column per field, every row as wide as
// the header, each value in its own column, the potentials exact.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "rig/telemetry_out/telemetry_csv.hpp"

namespace rig::telemetry_out {
namespace {

std::vector<std::string> cells(std::string line) {
  EXPECT_FALSE(line.empty());
  EXPECT_EQ(line.back(), '\n');
  line.pop_back();
  std::vector<std::string> out;
  size_t at = 0;
  for (;;) {
    const size_t comma = line.find(',', at);
    out.push_back(line.substr(at, comma - at));
    if (comma == std::string::npos) return out;
    at = comma + 1;
  }
}

// column -> value of one row, only the non-empty cells.
std::map<std::string, std::string> parse(const std::string& row) {
  const auto header = cells(telemetry_csv_header());
  const auto c = cells(row);
  EXPECT_EQ(c.size(), header.size()) << row;
  std::map<std::string, std::string> out;
  for (size_t i = 0; i < c.size() && i < header.size(); ++i)
    if (!c[i].empty()) out[header[i]] = c[i];
  return out;
}

TEST(TelemetryCsv, HeaderHasOneUniqueColumnPerField) {
  const auto header = cells(telemetry_csv_header());
  EXPECT_EQ(header, telemetry_csv_columns());
  EXPECT_EQ(std::set<std::string>(header.begin(), header.end()).size(), header.size());
  EXPECT_EQ(header[0], "t_s");
  EXPECT_EQ(header[1], "kind");
  EXPECT_EQ(header[2], "time_ms");
  size_t fields = 3;
  for (const auto& g : telemetry_csv_groups()) fields += g.fields.size();
  EXPECT_EQ(header.size(), fields);
}

TEST(TelemetryCsv, EachKindFillsItsOwnColumnsOnly) {
  protocols::TelemetryMessage m;
  m.id = protocols::TelemetryId::attitude;
  m.attitude = {1240, 1500, -2200, 3000, 100, -200, 4500};
  EXPECT_EQ(parse(telemetry_csv_row(1.25, m)),
            (std::map<std::string, std::string>{{"t_s", "1.250000"}, {"kind", "attitude"}, {"time_ms", "1240"},
                                                {"roll_cdeg", "1500"}, {"pitch_cdeg", "-2200"}, {"yaw_cdeg", "3000"},
                                                {"roll_rate_cdegps", "100"}, {"pitch_rate_cdegps", "-200"},
                                                {"yaw_rate_cdegps", "4500"}}));
  m.id = protocols::TelemetryId::status;
  m.status = {1300, protocols::FlightMode::failsafe, true, 0x0104, 10500, 2400};
  EXPECT_EQ(parse(telemetry_csv_row(2.0, m)),
            (std::map<std::string, std::string>{{"t_s", "2.000000"}, {"kind", "status"}, {"time_ms", "1300"},
                                                {"mode", "failsafe"}, {"armed", "1"}, {"failsafe_flags", "260"},
                                                {"battery_mv", "10500"}, {"loop_time_us", "2400"}}));
  m.id = protocols::TelemetryId::motors;
  m.motors = {7, {1100, 1200, 1300, 1400}, 550};
  const auto mo = parse(telemetry_csv_row(0.5, m));
  EXPECT_EQ(mo.at("motor1_us"), "1100");
  EXPECT_EQ(mo.at("motor4_us"), "1400");
  EXPECT_EQ(mo.at("throttle_permille"), "550");
  EXPECT_EQ(mo.size(), 3u + 5u);
  m.id = protocols::TelemetryId::escape_decision;
  m.escape_decision = {9000, 3, protocols::EscapeCommand::right, protocols::EscapeDecision::ignored_refractory,
                       40, 44, 123456, 5, 80};
  const auto e = parse(telemetry_csv_row(9.0, m));
  EXPECT_EQ(e.at("command"), "right");
  EXPECT_EQ(e.at("decision"), "ignored_refractory");
  EXPECT_EQ(e.at("capture_time_us"), "123456");
  EXPECT_EQ(e.at("decided_age_ms"), "80");
  EXPECT_EQ(e.size(), 3u + 8u);
  m.id = protocols::TelemetryId::faults;
  m.faults = {};
  m.faults.time_ms = 5;
  m.faults.link_crc_errors = 3;
  m.faults.escape_commands = 65535;
  const auto f = parse(telemetry_csv_row(0.1, m));
  EXPECT_EQ(f.at("link_crc_errors"), "3");
  EXPECT_EQ(f.at("imu_errors"), "0");
  EXPECT_EQ(f.at("escape_commands"), "65535");
  EXPECT_EQ(f.size(), 3u + 10u);
  const auto u = parse(telemetry_csv_undecodable_row(3.5, 32));
  EXPECT_EQ(u, (std::map<std::string, std::string>{{"t_s", "3.500000"}, {"kind", "undecodable"},
                                                   {"payload_bytes", "32"}}));
}

TEST(TelemetryCsv, PotentialsReadBackToTheSameFloat) {
  protocols::TelemetryMessage m;
  m.id = protocols::TelemetryId::lgmd;
  const float values[4] = {12.5f, 1.0f / 3.0f, 180.25f, -1.17549435e-38f};
  m.lgmd = {1260, protocols::EscapeCommand::up, 0x05, 0x0012, values[0], values[1], values[2], values[3]};
  const auto l = parse(telemetry_csv_row(1.26, m));
  EXPECT_EQ(l.at("last_command"), "up");
  EXPECT_EQ(l.at("lgmd_flags"), "5");
  EXPECT_EQ(l.at("detector_status"), "18");
  const char* names[4] = {"u_potential", "d_potential", "l_potential", "r_potential"};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(std::strtof(l.at(names[i]).c_str(), nullptr), values[i]) << names[i];
}

}  // namespace
}  // namespace rig::telemetry_out
