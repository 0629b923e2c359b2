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

TEST(ConsoleParams, GetSetAndListWithRangesAndUnitsOnTheGroundOnly) {
  fc::Params p;
  SimVehicle v(p, fc::mission::Mission{}, 1, [](SimVehicle& s) {
    // Before the "arm" SimVehicle types at boot: the FC is still on the ground.
    const std::string lines =
        "mission hover 1.00\nparam get vel_kp\nparam set vel_kp 2.5\nparam set vel_kp 11\n"
        "param set bogus 1\nparam get inertia_xx_kgm2\nparam set vel_kp 25E-1\nparam set vel_kp 2.5e\n"
        "param list\n";
    s.console_uart.inject(reinterpret_cast<const uint8_t*>(lines.data()), lines.size(), 0);
  });
  v.run_until_us(1000000);
  const std::string out = console(v);
  EXPECT_NE(out.find("ok param vel_kp = 1.5000 1/s [0.0000, 10.0000]"), std::string::npos) << out;
  EXPECT_NE(out.find("ok param set vel_kp = 2.5000 1/s [0.0000, 10.0000]"), std::string::npos) << out;
  EXPECT_NE(out.find("error: param set vel_kp: 11.0000 1/s out of range [0.0000, 10.0000]"), std::string::npos) << out;
  EXPECT_NE(out.find("error: param: no parameter named 'bogus' (param list shows them)"), std::string::npos) << out;
  EXPECT_NE(out.find("ok param inertia_xx_kgm2 = 0.0080 kg m^2 [0.0001, 0.5000]"), std::string::npos) << out;
  const std::string set_ok = "ok param set vel_kp = 2.5000 1/s [0.0000, 10.0000]";
  EXPECT_NE(out.find(set_ok, out.find(set_ok) + 1), std::string::npos) << "25E-1 is read: " << out;
  EXPECT_NE(out.find("error: param set: not a decimal number (sign, digits, fraction, exponent: -2.5e-3): '2.5e'"),
            std::string::npos)
      << out;
  // The list: every entry of the one table, paced through the 1 KiB queue, none dropped.
  for (size_t i = 0; i < fc::kParamCount; ++i)
    EXPECT_NE(out.find(std::string("param ") + fc::kParamTable[i].name + " = "), std::string::npos)
        << fc::kParamTable[i].name;
  EXPECT_NE(out.find("param vel_kp = 2.5000 1/s"), std::string::npos) << "the list shows the new value";
  EXPECT_NE(out.find("ok param list: " + std::to_string(fc::kParamCount) + " parameters"), std::string::npos) << out;
  // It flies with the new table, and refuses changes in the air.
  v.run_until_us(10000000);
  EXPECT_EQ(v.fc->mode(), FlightMode::hover);
  EXPECT_NEAR(v.quad.position.z, 1.0, 0.05);
  const std::string in_air = "param set vel_kp 1.0\n";
  v.console_uart.inject(reinterpret_cast<const uint8_t*>(in_air.data()), in_air.size(), v.clock.now_us());
  v.run_for_s(0.2);
  EXPECT_NE(console(v).find("error: param set vel_kp: only on the ground, disarmed"), std::string::npos) << console(v);
}

}  // namespace
