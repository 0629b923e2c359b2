#include "fc/estimation/flow_velocity.hpp"

namespace fc::estimation {

using math::Vec3;

FlowVelocity flow_velocity(const drivers::FlowSample& s, const math::Quat& q, float height_m,
                           float climb_rate_mps, const FlowLimits& limits) {
  FlowVelocity out;
  const Vec3 body_z_in_world = q.rotate({0.0f, 0.0f, 1.0f});
  const float cos_tilt = body_z_in_world.z;
  if (s.dt_s <= 0.0f || static_cast<float>(s.quality) < limits.min_quality || cos_tilt < 0.5f ||
      height_m < limits.min_height_m || height_m > limits.max_height_m)
    return out;
  const float d = height_m / cos_tilt;
  const float vbx = -d * (s.flow_y_rad - s.gyro_y_rad) / s.dt_s;
  const float vby = d * (s.flow_x_rad - s.gyro_x_rad) / s.dt_s;
  // world z = R row 2 . v_body  ->  solve for the body z component
  const Vec3 r2 = q.rotate_inverse({0.0f, 0.0f, 1.0f});  // row 2 of R (body->world)
  const float vbz = (climb_rate_mps - r2.x * vbx - r2.y * vby) / r2.z;
  out.body_mps = {vbx, vby, vbz};
  out.world_mps = q.rotate(out.body_mps);
  out.valid = true;
  return out;
}

}  // namespace fc::estimation
