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
  // torque in N m, body frame
  math::Vec3 update(const math::Quat& target, const math::Quat& attitude, const math::Vec3& rate_radps,
                    float dt_s);
  const math::Vec3& rate_setpoint() const { return rate_sp_; }

 private:
  Params p_;
  math::Vec3 rate_integral_{};
  math::Vec3 rate_sp_{};
};

}  // namespace fc::control
