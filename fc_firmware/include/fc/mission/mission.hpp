#pragma once
// A mission: legs flown one after another between take-off and landing, in
// the flow-odometry frame (origin and x axis: where and how the vehicle
// stood when it armed).
//   hover          hold the position where the leg began, for duration_s
//   hover_until    the same, until duration_s seconds after boot (the rig's
//                  "forward_start_s": trial time)
//   hold_velocity  fly at (x, y) m/s in the arming heading frame, for duration_s
//   waypoint       fly to (x, y) m at up to cruise_speed_mps, done within
//                  waypoint_radius_m; z is its height (0: the mission's)
// After the last leg: land if land_at_end, else hover where it ended.
#include <cstdint>

#include "fc/params.hpp"

namespace fc::mission {

enum class LegKind : uint8_t { hover, hover_until, hold_velocity, waypoint };

struct Leg {
  LegKind kind = LegKind::hover;
  float x = 0.0f;
  float y = 0.0f;
  float duration_s = 0.0f;
  float z = 0.0f;
};

struct Mission {
  static constexpr uint8_t kMaxLegs = 16;
  Leg legs[kMaxLegs] = {};
  uint8_t count = 0;
  float altitude_m = 0.0f;  // 0: Params::takeoff_height_m
  bool land_at_end = true;
  bool add(const Leg& leg) {
    if (count >= kMaxLegs) return false;
    legs[count++] = leg;
    return true;
  }
};

// The paper's flights: take off, hover, hold a forward speed (toward the
// obstacle), hover, land.
inline Mission forward_flight_mission(const Params& p) {
  Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 2.0f});
  m.add({LegKind::hold_velocity, p.cruise_speed_mps, 0.0f, p.cruise_time_s});
  m.add({LegKind::hover, 0.0f, 0.0f, 2.0f});
  return m;
}

}  // namespace fc::mission
