#include "emulators/esc_motor/esc_motor.hpp"

#include <algorithm>
#include <cmath>

namespace emulators::esc_motor {

void EscMotor::set_pulse_us(double pulse_us) {
  if (pulse_us < params_.pulse_valid_min_us || pulse_us > params_.pulse_valid_max_us) {
    throttle_ = 0.0;
    return;  // not a valid frame: the signal timeout keeps running
  }
  since_pulse_s_ = 0.0;
  const double t = (pulse_us - params_.pulse_min_us) / (params_.pulse_max_us - params_.pulse_min_us);
  throttle_ = std::clamp(t, 0.0, 1.0);
  if (throttle_ < params_.start_throttle) throttle_ = 0.0;
}

void EscMotor::step(double dt_s) {
  since_pulse_s_ += dt_s;
  const double command = since_pulse_s_ > params_.signal_timeout_s ? 0.0 : throttle_ * params_.max_speed_radps;
  const double tau = command >= speed_radps_ ? params_.tau_up_s : params_.tau_down_s;
  // exact discretisation of the first-order lag: stable for any dt
  const double alpha = 1.0 - std::exp(-dt_s / tau);
  speed_radps_ += (command - speed_radps_) * alpha;
}

double EscMotor::thrust_n() const { return params_.k_thrust * speed_radps_ * speed_radps_; }

double EscMotor::reaction_torque_nm() const {
  return -static_cast<double>(static_cast<int>(spin_)) * params_.k_torque * speed_radps_ * speed_radps_;
}

}  // namespace emulators::esc_motor
