#include "fc/estimation/attitude_filter.hpp"

#include <cmath>

namespace fc::estimation {

using math::Vec3;

void AttitudeFilter::reset_from_accel(const Vec3& a) {
  const float roll = std::atan2(a.y, a.z);
  const float pitch = std::atan2(-a.x, std::sqrt(a.y * a.y + a.z * a.z));
  q_ = math::Quat::from_euler(roll, pitch, 0.0f);
  bias_ = {};
}

void AttitudeFilter::update(const Vec3& gyro, const Vec3& accel, float dt, const Vec3& own_accel_world) {
  rate_ = gyro - bias_;
  Vec3 correction{};
  const float a_norm = math::norm(accel);
  accel_used_ = std::fabs(a_norm - math::kGravity) < gains_.accel_band_mps2;
  if (accel_used_) {
    // measured "up" (specific force at rest) against the estimated one
    const Vec3 measured_up = accel / a_norm;
    const Vec3 expected_world{own_accel_world.x, own_accel_world.y, own_accel_world.z + math::kGravity};
    Vec3 estimated_up = q_.rotate_inverse(expected_world);
    estimated_up = estimated_up / math::norm(estimated_up);
    const Vec3 error = math::cross(measured_up, estimated_up);
    // A large error is a start-up or recovery transient, not gyro bias:
    // learning from it would leave a false bias that decays at the slow
    // rate ki/kp. Below ~6 deg the integral learns.
    if (math::norm(error) < 0.1f) bias_ -= gains_.ki * dt * error;
    correction = gains_.kp * error;
  }
  q_.integrate(rate_ + correction, dt);
}

}  // namespace fc::estimation
