#include "fc/control/mixer.hpp"

#include <cmath>

namespace fc::control {

namespace {
constexpr float kInvSqrt2 = 0.70710678f;
}

MotorOutput Mixer::stopped() {
  MotorOutput out;
  for (uint8_t i = 0; i < pinout::kMotorCount; ++i) out.pulse_us[i] = pinout::kEscPulseMinUs;
  return out;
}

uint16_t Mixer::pulse_for_thrust(float thrust_n) const {
  const float t = std::sqrt(math::clamp(thrust_n / p_.motor_thrust_max_n, 0.0f, 1.0f));
  const float span = static_cast<float>(pinout::kEscPulseMaxUs - pinout::kEscPulseMinUs);
  return static_cast<uint16_t>(static_cast<float>(pinout::kEscPulseMinUs) + span * t + 0.5f);
}

MotorOutput Mixer::mix(float thrust_n, const math::Vec3& tau) const {
  const float a = p_.arm_length_m * kInvSqrt2;
  const float k = p_.yaw_torque_per_thrust_m;
  const float f_min = p_.motor_thrust_max_n * p_.idle_throttle * p_.idle_throttle;
  const float f_max = p_.motor_thrust_max_n;
  auto solve = [&](float collective, float yaw, float* f) {
    const float c = collective / 4.0f, rx = tau.x / (4.0f * a), ry = tau.y / (4.0f * a);
    const float rz = k > 0.0f ? yaw / (4.0f * k) : 0.0f;
    f[0] = c + rx - ry + rz;
    f[1] = c - rx - ry - rz;
    f[2] = c - rx + ry + rz;
    f[3] = c + rx + ry - rz;
  };
  auto spread = [&](const float* f, float& lo, float& hi) {
    lo = f[0]; hi = f[0];
    for (int i = 1; i < 4; ++i) { lo = f[i] < lo ? f[i] : lo; hi = f[i] > hi ? f[i] : hi; }
  };
  MotorOutput out;
  float f[4];
  solve(thrust_n, tau.z, f);
  float lo, hi;
  spread(f, lo, hi);
  if (lo < f_min || hi > f_max) {
    out.saturated = true;
    solve(thrust_n, 0.0f, f);  // yaw gives way
    spread(f, lo, hi);
    float shift = 0.0f;
    if (hi - lo > f_max - f_min) shift = (f_min + f_max) / 2.0f - (lo + hi) / 2.0f;  // cannot fit: centre it
    else if (lo < f_min) shift = f_min - lo;
    else if (hi > f_max) shift = f_max - hi;
    for (float& x : f) x += shift;
  }
  for (int i = 0; i < 4; ++i) {
    out.thrust_n[i] = math::clamp(f[i], f_min, f_max);
    out.pulse_us[i] = pulse_for_thrust(out.thrust_n[i]);
  }
  return out;
}

}  // namespace fc::control
