#include "fc/control/position_controller.hpp"

#include <cmath>

namespace fc::control {

using math::clamp;
using math::Vec3;

AttitudeTarget PositionController::update(const Setpoint& sp, const estimation::StateEstimate& est,
                                          float dt) {
  const float lim = p_.integrator_limit;
  // --- vertical ---
  float climb_sp = sp.velocity_mps.z;
  if (sp.vertical == VerticalMode::height)
    climb_sp = (sp.alt_kp_per_s > 0.0f ? sp.alt_kp_per_s : p_.alt_kp) * (sp.position_m.z - est.height_m);
  const float climb_cap = sp.climb_rate_max_mps > 0.0f ? sp.climb_rate_max_mps : p_.climb_rate_max_mps;
  const float climb_max = sp.max_climb_mps < climb_cap ? sp.max_climb_mps : climb_cap;
  climb_sp = clamp(climb_sp, -climb_max, climb_max);
  const float climb_err = climb_sp - est.climb_rate_mps;
  climb_integral_ = clamp(climb_integral_ + p_.climb_ki * climb_err * dt, -lim, lim);
  float az = (sp.climb_kp_per_s > 0.0f ? sp.climb_kp_per_s : p_.climb_kp) * climb_err + climb_integral_;
  if (sp.climb_accel_max_mps2 > 0.0f) az = clamp(az, -sp.climb_accel_max_mps2, sp.climb_accel_max_mps2);

  // --- horizontal ---
  Vec3 a{};
  if (sp.horizontal == HorizontalMode::level) {
    vel_sp_ = {};
    vel_integral_ = {};
  } else {
    Vec3 v_sp{sp.velocity_mps.x, sp.velocity_mps.y, 0.0f};
    if (sp.horizontal == HorizontalMode::position) {
      v_sp.x += p_.pos_kp * (sp.position_m.x - est.position_m.x);
      v_sp.y += p_.pos_kp * (sp.position_m.y - est.position_m.y);
    }
    const float speed = std::sqrt(v_sp.x * v_sp.x + v_sp.y * v_sp.y);
    if (sp.horizontal == HorizontalMode::position && speed > sp.max_speed_mps) v_sp *= sp.max_speed_mps / speed;
    vel_sp_ = v_sp;
    const Vec3 err{v_sp.x - est.velocity_mps.x, v_sp.y - est.velocity_mps.y, 0.0f};
    vel_integral_.x = clamp(vel_integral_.x + p_.vel_ki * err.x * dt, -lim, lim);
    vel_integral_.y = clamp(vel_integral_.y + p_.vel_ki * err.y * dt, -lim, lim);
    a = (sp.vel_kp_per_s > 0.0f ? sp.vel_kp_per_s : p_.vel_kp) * err + vel_integral_;
    a.x += sp.accel_ff_mps2.x;
    a.y += sp.accel_ff_mps2.y;
    const float a_h = std::sqrt(a.x * a.x + a.y * a.y);
    const float a_max = sp.accel_max_mps2 > 0.0f ? sp.accel_max_mps2 : p_.accel_max_mps2;
    if (a_h > a_max) a *= a_max / a_h;
  }

  // --- acceleration -> thrust direction, tilt-limited ---
  Vec3 f{a.x, a.y, math::kGravity + az};
  if (f.z < 0.2f * math::kGravity) f.z = 0.2f * math::kGravity;  // never ask to push down
  const float h = std::sqrt(f.x * f.x + f.y * f.y);
  const float h_max = f.z * std::tan(sp.tilt_max_rad > 0.0f ? sp.tilt_max_rad : p_.tilt_max_rad);
  if (h > h_max) { f.x *= h_max / h; f.y *= h_max / h; }

  AttitudeTarget out;
  out.attitude = math::attitude_from_thrust_and_yaw(f, sp.yaw_rad);
  out.att_kp_per_s = sp.att_kp_per_s;
  out.rate_max_radps = sp.rate_max_radps;
  // thrust along the *current* body z that gives the wanted vertical accel
  const float cos_tilt = est.attitude.rotate({0.0f, 0.0f, 1.0f}).z;
  out.thrust_n = p_.mass_kg * f.z / (cos_tilt > 0.7f ? cos_tilt : 0.7f);
  return out;
}

}  // namespace fc::control
