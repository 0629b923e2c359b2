#pragma once
// X-quadcopter mixer: collective thrust and body torques -> four motor
// thrusts -> ESC pulse widths. Motor order and spin as in board_pinout.hpp
// (ch0 FL CW, ch1 FR CCW, ch2 RR CW, ch3 RL CCW; arms at 45 degrees, length
// arm_length_m). A clockwise rotor's drag turns the body counter-clockwise
// (+z), so
//   tau_x = a (F0 - F1 - F2 + F3),  tau_y = -a (F0 + F1 - F2 - F3),
//   tau_z = k (F0 - F1 + F2 - F3),  T = F0 + F1 + F2 + F3,  a = arm / sqrt(2).
// When a motor would leave [idle, max], yaw gives way first, then the
// collective is shifted, so roll and pitch (what keeps it upright) win.
// Thrust to pulse: F = F_max t^2 (rotor speed linear in throttle t, thrust
// quadratic in speed), pulse = 1000 + 1000 t microseconds.
#include <cstdint>

#include "fc/board_pinout.hpp"
#include "fc/math/vec3.hpp"
#include "fc/params.hpp"

namespace fc::control {

struct MotorOutput {
  float thrust_n[pinout::kMotorCount] = {};
  uint16_t pulse_us[pinout::kMotorCount] = {};
  bool saturated = false;
};

class Mixer {
 public:
  explicit Mixer(const Params& p) : p_(p) {}
  MotorOutput mix(float thrust_n, const math::Vec3& torque_nm) const;
  // every motor stopped (disarmed)
  static MotorOutput stopped();
  uint16_t pulse_for_thrust(float thrust_n) const;

 private:
  Params p_;
};

}  // namespace fc::control
