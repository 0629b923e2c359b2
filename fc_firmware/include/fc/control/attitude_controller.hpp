#pragma once
// The inner loops: attitude error (quaternion, shortest way) -> body rate
// setpoint (P), rate error -> angular acceleration (PI) -> torque through the
// inertia estimate.
#include "fc/math/quat.hpp"
#include "fc/math/vec3.hpp"
#include "fc/params.hpp"

namespace fc::control {

class AttitudeController {
 public:
  explicit AttitudeController(const Params& p) : p_(p) {}
  void reset() { rate_integral_ = {}; }
  // torque in N m, body frame. att_kp_per_s, rate_max_radps > 0 replace
  // Params::att_kp (roll and pitch) and Params::rate_max_radps for this cycle.
  math::Vec3 update(const math::Quat& target, const math::Quat& attitude, const math::Vec3& rate_radps,
                    float dt_s, float att_kp_per_s = 0.0f, float rate_max_radps = 0.0f);
  const math::Vec3& rate_setpoint() const { return rate_sp_; }

 private:
  Params p_;
  math::Vec3 rate_integral_{};
  math::Vec3 rate_sp_{};
};

}  // namespace fc::control
