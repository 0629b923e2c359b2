#pragma once
// Attitude from gyro and accelerometer: Mahony's explicit complementary
// filter on SO(3) (Mahony, Hamel, Pflimlin, IEEE TAC 2008, "passive" form
// with gyro-bias integral). A multirotor's accelerometer reads thrust plus
// drag, always close to body z, so it shows "up" only when the vehicle does
// not accelerate: the reference is therefore the expected specific force
// R^T (a_world + g), with the vehicle's own acceleration a_world supplied
// by the caller (the estimator derives it from the flow velocity), as
// ArduPilot's DCM does with GPS velocity. The accelerometer is used only
// while its magnitude is within a band around g. No magnetometer: yaw is integrated gyro and
// drifts with the residual z bias; the flow-odometry frame turns with it.
#include "fc/math/quat.hpp"
#include "fc/math/vec3.hpp"

namespace fc::estimation {

class AttitudeFilter {
 public:
  struct Gains {
    float kp = 1.0f;          // 1/s
    float ki = 0.05f;         // 1/s^2
    float accel_band_mps2 = 1.5f;
  };

  explicit AttitudeFilter(const Gains& gains) : gains_(gains) {}

  // Roll and pitch straight from a still accelerometer (boot), yaw 0.
  void reset_from_accel(const math::Vec3& accel_mps2);
  void reset(const math::Quat& q) { q_ = q; bias_ = {}; }
  void update(const math::Vec3& gyro_radps, const math::Vec3& accel_mps2, float dt_s,
              const math::Vec3& own_accel_world_mps2 = {});

  const math::Quat& attitude() const { return q_; }
  const math::Vec3& gyro_bias() const { return bias_; }
  // The last gyro sample minus the estimated bias (what the rate loop uses).
  const math::Vec3& rate() const { return rate_; }
  bool accel_used() const { return accel_used_; }

 private:
  Gains gains_;
  math::Quat q_{};
  math::Vec3 bias_{};   // estimated gyro bias, rad/s (sign: gyro = true + bias)
  math::Vec3 rate_{};
  bool accel_used_ = false;
};

}  // namespace fc::estimation
