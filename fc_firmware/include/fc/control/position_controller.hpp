#pragma once
// The outer loops of the cascade: position -> velocity -> acceleration for
// the horizontal plane, height -> climb rate -> vertical acceleration, then
// acceleration -> (attitude, collective thrust). PI on velocity and climb
// rate (the integrators absorb a wrong mass or hover-thrust estimate and
// steady wind); P on position and height.
#include "fc/control/setpoint.hpp"
#include "fc/estimation/estimator.hpp"
#include "fc/math/quat.hpp"
#include "fc/params.hpp"

namespace fc::control {

struct AttitudeTarget {
  math::Quat attitude;
  float thrust_n = 0.0f;
  float att_kp_per_s = 0.0f;    // > 0: overrides Params::att_kp (from the setpoint)
  float rate_max_radps = 0.0f;  // > 0: overrides Params::rate_max_radps (from the setpoint)
};

class PositionController {
 public:
  explicit PositionController(const Params& p) : p_(p) {}
  void reset() { vel_integral_ = {}; climb_integral_ = 0.0f; }
  AttitudeTarget update(const Setpoint& sp, const estimation::StateEstimate& est, float dt_s);
  const math::Vec3& velocity_setpoint() const { return vel_sp_; }

 private:
  Params p_;
  math::Vec3 vel_integral_{};
  float climb_integral_ = 0.0f;
  math::Vec3 vel_sp_{};
};

}  // namespace fc::control
