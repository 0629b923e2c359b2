#pragma once
// One ESC driving one motor and propeller.
//
//   throttle t = clamp((pulse_us - pulse_min_us) / (pulse_max_us - pulse_min_us), 0, 1);
//                below start_throttle the ESC keeps the motor stopped
//   rotor speed command w_c = w_max * t            (rad/s)
//   d w / dt = (w_c - w) / tau                     (first-order lag; tau_down when slowing)
//   thrust F = k_thrust * w^2                      (N, along the motor axis, body +z)
//   reaction torque Q = -spin * k_torque * w^2     (N m about body z; spin = +1 for a
//                rotor turning counter-clockwise seen from above, whose drag turns the
//                body clockwise)
//
// A pulse outside the ESC's valid window (or none for more than
// signal_timeout_s: a lost PWM frame) stops the motor, as ESC firmware does.
//
// The rig's Bullet vehicle applies thrust_n() at the motor's position and
// reaction_torque_nm() about body z; step(dt) once per physics step.
#include <cstdint>

namespace emulators::esc_motor {

struct EscMotorParams {
  double pulse_min_us = 1000.0;     // ESC calibration: stopped
  double pulse_max_us = 2000.0;     // ESC calibration: full throttle
  double pulse_valid_min_us = 800.0;   // outside [valid_min, valid_max]: no signal
  double pulse_valid_max_us = 2200.0;
  double start_throttle = 0.05;     // ESC firmware: below this the motor stays off
  double max_speed_radps = 1100.0;  // ~10500 rpm: 920 kV motor on 3S under an 8-inch prop
  double k_thrust = 4.96e-6;        // N/(rad/s)^2: 6 N at max speed (8x4.5 propeller data)
  double k_torque = 7.9e-8;         // N m/(rad/s)^2: k_torque/k_thrust = 0.016 m
  double tau_up_s = 0.04;           // speed-up time constant (small quad motors: 30-60 ms)
  double tau_down_s = 0.06;         // slow-down is passive (drag only), a little slower
  double signal_timeout_s = 0.1;    // ESC firmware failsafe: no valid pulse -> stop
};

enum class Spin : int8_t { clockwise = -1, counter_clockwise = +1 };

class EscMotor {
 public:
  explicit EscMotor(Spin spin, const EscMotorParams& params = {}) : spin_(spin), params_(params) {}

  // The pulse width the FC's timer currently outputs (microseconds).
  void set_pulse_us(double pulse_us);
  void step(double dt_s);

  double throttle() const { return throttle_; }
  double rotor_speed_radps() const { return speed_radps_; }
  double thrust_n() const;
  double reaction_torque_nm() const;
  const EscMotorParams& params() const { return params_; }

 private:
  Spin spin_;
  EscMotorParams params_;
  double throttle_ = 0.0;
  double speed_radps_ = 0.0;
  double since_pulse_s_ = 1e9;  // no pulse yet
};

}  // namespace emulators::esc_motor
