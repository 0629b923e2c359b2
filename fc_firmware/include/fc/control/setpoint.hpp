#pragma once
// What the mission, the escape command and the failsafe ask of the
// controllers: one setpoint per cycle, in the flow-odometry world frame.
#include <cstdint>

#include "fc/math/vec3.hpp"

namespace fc::control {

enum class HorizontalMode : uint8_t {
  position,  // hold / fly to position_m.x, .y (velocity_mps.x, .y as feed-forward)
  velocity,  // hold velocity_mps.x, .y
  level,     // no horizontal estimate: zero tilt, let it drift
};

enum class VerticalMode : uint8_t {
  height,      // hold position_m.z (height above the floor)
  climb_rate,  // hold velocity_mps.z
};

struct Setpoint {
  HorizontalMode horizontal = HorizontalMode::position;
  VerticalMode vertical = VerticalMode::height;
  math::Vec3 position_m;
  math::Vec3 velocity_mps;
  float yaw_rad = 0.0f;
  float max_speed_mps = 1.0f;  // horizontal speed limit in position mode
  float max_climb_mps = 5.0f;  // climb/descent limit in height mode (also capped by climb_rate_max_mps)
  float vel_kp_per_s = 0.0f;   // > 0: the velocity loop's gain for this cycle instead of Params::vel_kp
  float accel_max_mps2 = 0.0f; // > 0: horizontal accel limit instead of Params::accel_max_mps2
  float tilt_max_rad = 0.0f;   // > 0: tilt limit instead of Params::tilt_max_rad
};

}  // namespace fc::control
