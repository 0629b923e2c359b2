#pragma once
// Horizontal velocity from optic flow. The PX4Flow reports the image's
// angular rate integrated over dt, signed so that it equals its gyro for a
// rotation in place (fc/drivers/px4flow.hpp). Subtracting the gyro integral
// of the same window removes rotation; what is left, times the distance
// along the optical axis d = height / cos(tilt), is the body velocity:
//   v_bx = -d (flow_y - gyro_y) / dt,   v_by = d (flow_x - gyro_x) / dt.
// The vertical body component follows from the height filter's climb rate,
// and the whole vector is rotated into the world frame.
#include "fc/drivers/px4flow.hpp"
#include "fc/math/quat.hpp"
#include "fc/math/vec3.hpp"

namespace fc::estimation {

struct FlowVelocity {
  bool valid = false;
  math::Vec3 body_mps;    // x, y from flow; z from the climb rate
  math::Vec3 world_mps;
};

struct FlowLimits {
  float min_quality = 60.0f;
  float min_height_m = 0.10f;
  float max_height_m = 4.0f;
};

FlowVelocity flow_velocity(const drivers::FlowSample& s, const math::Quat& attitude, float height_m,
                           float climb_rate_mps, const FlowLimits& limits);

}  // namespace fc::estimation
