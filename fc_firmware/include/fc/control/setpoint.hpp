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
  math::Vec3 accel_ff_mps2;    // horizontal (world) acceleration feed-forward, added before the accel limit
  float att_kp_per_s = 0.0f;   // > 0: the attitude loop's gain instead of Params::att_kp (roll, pitch)
  float rate_max_radps = 0.0f; // > 0: body rate limit instead of Params::rate_max_radps
  float climb_rate_max_mps = 0.0f;  // > 0: climb/descent limit instead of Params::climb_rate_max_mps
  float alt_kp_per_s = 0.0f;        // > 0: height error -> climb rate gain instead of Params::alt_kp
  float climb_kp_per_s = 0.0f;      // > 0: the climb-rate loop's gain instead of Params::climb_kp
  float climb_accel_max_mps2 = 0.0f; // > 0: |vertical accel| limit (none otherwise)
};

}  // namespace fc::control
