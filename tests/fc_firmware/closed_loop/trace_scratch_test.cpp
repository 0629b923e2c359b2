#include <gtest/gtest.h>
#include <cstdio>
#include <cstdlib>
#include "helpers/sim_vehicle.hpp"
TEST(Scratch, Trace) {
  if (!std::getenv("FC_TRACE")) GTEST_SKIP();
  fc::Params p;
  fc::mission::Mission m;
  m.add({fc::mission::LegKind::hover, 0, 0, 5});
  m.add({fc::mission::LegKind::hold_velocity, 0.5f, 0, 5});
  fc_test::SimVehicle v(p, m);
  for (int i = 0; i < 200; ++i) {
    v.run_for_s(0.1);
    const auto& e = v.fc->estimate();
    std::printf("t=%.1f ph=%d mode=%d fl=%04x z=%.3f hz=%.3f vz=%.2f x=%.2f ex=%.2f vx=%.2f evx=%.2f roll=%.3f pitch=%.3f pw=%d %d %d %d\n", v.t_s(),
      (int)v.fc->sequencer().phase(), (int)v.fc->mode(), v.fc->failsafe().flags, v.quad.position.z, e.height_m, e.climb_rate_mps,
      v.quad.position.x, e.position_m.x, v.quad.velocity.x, e.velocity_mps.x, e.attitude.roll(), e.attitude.pitch(),
      v.pwm.pulse_us(0), v.pwm.pulse_us(1), v.pwm.pulse_us(2), v.pwm.pulse_us(3));
  }
  for (auto c : v.console_uart.written()) std::putchar(c);
}
