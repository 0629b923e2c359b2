// Closed loop: the mission typed on the console, as the rig's trial runner sends it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "helpers/sim_vehicle.hpp"

namespace {

using fc_test::SimVehicle;
using protocols::FlightMode;

std::string console(const SimVehicle& v) {
  return std::string(v.console_uart.written().begin(), v.console_uart.written().end());
}

TEST(ConsoleMission, ForwardMissionAtItsAltitudeSpeedAndStartTime) {
  fc::Params p;
  // nothing built in, and no arm yet: SimVehicle types "arm" at boot, so give
  // the mission in the same breath (the rig sends all lines at start)
  SimVehicle v(p, fc::mission::Mission{}, 1, [](SimVehicle& s) {
    const std::string lines = "avoid on\nmission forward 1.30 0.40 12.00\n";
    s.console_uart.inject(reinterpret_cast<const uint8_t*>(lines.data()), lines.size(), 0);
  });
  v.run_until_us(11500000);
  EXPECT_EQ(v.fc->mode(), FlightMode::hover);
  EXPECT_NEAR(v.quad.position.z, 1.30, 0.05);
  EXPECT_LT(std::fabs(v.quad.velocity.x), 0.05);
  v.run_until_us(17000000);
  EXPECT_EQ(v.fc->mode(), FlightMode::cruise);
  EXPECT_NEAR(v.quad.velocity.x, 0.40, 0.04);
  EXPECT_NE(console(v).find("ok mission forward legs=2 altitude_cm=130"), std::string::npos) << console(v);
  EXPECT_NE(console(v).find("ok arm"), std::string::npos) << console(v);
}

TEST(ConsoleMission, WaypointsAreFlownInOrderThenItHovers) {
  fc::Params p;
  SimVehicle v(p, fc::mission::Mission{}, 1, [](SimVehicle& s) {
    const std::string lines = "mission waypoints 1.00\nwaypoint 1.00 0.00 0.00\nwaypoint 1.00 1.00 1.50\n";
    s.console_uart.inject(reinterpret_cast<const uint8_t*>(lines.data()), lines.size(), 0);
  });
  bool reached_first = false;
  v.each_ms = [&](SimVehicle& s) {
    if (std::hypot(s.quad.position.x - 1.0, s.quad.position.y) < 0.2) reached_first = true;
  };
  v.run_until_us(30000000);
  EXPECT_TRUE(reached_first);
  EXPECT_NEAR(v.quad.position.x, 1.0, 0.2);
  EXPECT_NEAR(v.quad.position.y, 1.0, 0.2);
  EXPECT_NEAR(v.quad.position.z, 1.5, 0.05);
  EXPECT_EQ(v.fc->mode(), FlightMode::hover);
}

TEST(ConsoleMission, AvoidOffLogsEscapesButDoesNotFlyThem) {
  fc::Params p;
  SimVehicle v(p, fc::mission::Mission{}, 1, [](SimVehicle& s) {
    const std::string lines = "avoid off\nmission hover 1.00\n";
    s.console_uart.inject(reinterpret_cast<const uint8_t*>(lines.data()), lines.size(), 0);
  });
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::hover; }, 20.0));
  v.run_for_s(2.0);
  const double y0 = v.quad.position.y;
  v.detector.collision = true;
  v.detector.escape = protocols::EscapeCommand::left;
  v.run_for_s(2.0);
  EXPECT_EQ(v.fc->mode(), FlightMode::hover);
  EXPECT_NEAR(v.quad.position.y, y0, 0.05);
  EXPECT_EQ(v.fc->commands().stats().escapes_started, 1u);  // seen and counted
}

TEST(ConsoleMission, BadLinesAreAnsweredAndChangeNothing) {
  fc::Params p;
  SimVehicle v(p, fc::mission::Mission{}, 1, [](SimVehicle& s) {
    const std::string lines = "mission hover 9.00\nwaypoint 1 1 1\nlaunch\n";
    s.console_uart.inject(reinterpret_cast<const uint8_t*>(lines.data()), lines.size(), 0);
  });
  v.run_for_s(1.0);
  const std::string out = console(v);
  EXPECT_NE(out.find("error: altitude 900 cm out of range [30, 400] cm"), std::string::npos) << out;
  EXPECT_NE(out.find("error: waypoint before 'mission waypoints ALT_M'"), std::string::npos) << out;
  EXPECT_NE(out.find("error: unknown command"), std::string::npos) << out;
}

}  // namespace
