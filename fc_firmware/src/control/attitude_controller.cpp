#include "fc/control/attitude_controller.hpp"

namespace fc::control {

using math::clamp;
using math::Vec3;

Vec3 AttitudeController::update(const math::Quat& target, const math::Quat& attitude, const Vec3& rate,
                                float dt, float att_kp_per_s, float rate_max_radps) {
  math::Quat e = attitude.conjugate() * target;  // rotation from current to target, body frame
  if (e.w < 0.0f) e = {-e.w, -e.x, -e.y, -e.z};
  const float rmax = rate_max_radps > 0.0f ? rate_max_radps : p_.rate_max_radps;
  const float kp = att_kp_per_s > 0.0f ? att_kp_per_s : p_.att_kp;
  rate_sp_ = {clamp(2.0f * kp * e.x, -rmax, rmax), clamp(2.0f * kp * e.y, -rmax, rmax),
              clamp(2.0f * p_.yaw_att_kp * e.z, -rmax, rmax)};
  const Vec3 err = rate_sp_ - rate;
  const float lim = p_.integrator_limit;
  rate_integral_.x = clamp(rate_integral_.x + p_.rate_ki * err.x * dt, -lim, lim);
  rate_integral_.y = clamp(rate_integral_.y + p_.rate_ki * err.y * dt, -lim, lim);
  rate_integral_.z = clamp(rate_integral_.z + p_.rate_ki * err.z * dt, -lim, lim);
  const Vec3 alpha{p_.rate_kp * err.x + rate_integral_.x, p_.rate_kp * err.y + rate_integral_.y,
                   p_.yaw_rate_kp * err.z + rate_integral_.z};
  return {p_.inertia_xx_kgm2 * alpha.x, p_.inertia_xx_kgm2 * alpha.y, p_.inertia_zz_kgm2 * alpha.z};
}

}  // namespace fc::control
