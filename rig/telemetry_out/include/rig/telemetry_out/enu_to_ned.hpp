#pragma once
// The rig's frames to MAVLink's. The rig's world is ENU (x east, y north,
// z up) and its body frame FLU (x forward, y left, z up); MAVLink's world is
// NED (x north, y east, z down) and its body frame FRD (x forward, y right,
// z down). So:
//   position, velocity  (n, e, d)  = (y, x, -z)
//   body rates          (p, q, r)  = (p, -q, -r)
//   Euler angles (ZYX)  roll_ned = roll, pitch_ned = -pitch,
//                       yaw_ned = pi/2 - yaw   (wrapped to (-pi, pi])
// (yaw 0 faces east in ENU and north in NED: facing east is yaw 90 deg NED).
#include "protocols/mavlink.hpp"
#include "protocols/telemetry.hpp"

namespace rig::telemetry_out {

protocols::mavlink::Attitude to_mavlink(const protocols::AttitudeTelemetry& enu);
protocols::mavlink::LocalPositionNed to_mavlink(const protocols::PositionTelemetry& enu);

// Wraps an angle to (-pi, pi].
double wrap_pi(double rad);

}  // namespace rig::telemetry_out
