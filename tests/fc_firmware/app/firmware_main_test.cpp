// The entry point as a port calls it: on a fake board it boots, flies its
// built-in mission (take-off, hover, forward flight, land) and returns when
// the board stops running.
#include <gtest/gtest.h>

#include <string>

#include "helpers/sim_vehicle.hpp"

TEST(FirmwareMain, FliesTheBuiltInMissionAndReturnsWhenTheBoardStops) {
  fc::Params p;
  fc_test::SimVehicle v(p, fc::mission::Mission{});  // this vehicle's own controller stays idle
  // firmware_main builds its own FlightController on the same board
  v.board.stop_at_us = 40000000;
  double highest = 0.0, farthest = 0.0;
  v.each_ms = [&](fc_test::SimVehicle& s) {
    highest = std::max(highest, s.quad.position.z);
    farthest = std::max(farthest, s.quad.position.x);
  };
  EXPECT_EQ(firmware_main(v.board), 0);
  EXPECT_GE(v.clock.now_us(), 40000000u);
  EXPECT_NEAR(highest, p.takeoff_height_m, 0.08);
  // forward at cruise_speed for cruise_time_s, less the speed-up
  EXPECT_NEAR(farthest, p.cruise_speed_mps * p.cruise_time_s, 1.5);
  const std::string console(v.console_uart.written().begin(), v.console_uart.written().end());
  EXPECT_NE(console.find("fc: boot imu=ok flow=ok ranger=ok radio=ok pwm=ok"), std::string::npos) << console;
  EXPECT_NE(console.find("mode cruise"), std::string::npos) << console;
  EXPECT_NE(console.find("mode land"), std::string::npos) << console;
  EXPECT_DOUBLE_EQ(v.quad.position.z, 0.0);  // landed
  for (uint8_t i = 0; i < 4; ++i) EXPECT_EQ(v.pwm.pulse_us(i), 1000);
}
