#pragma once
// The debug console's commands (USART3, one per line, as an operator types
// them on a real board, and as the rig's trial runner sends them):
//   arm                                    arm and fly the mission (on the ground only)
//   avoid on|off                           act on the detector's escapes, or only log them
//   mission hover ALT_M                    take off to ALT_M and hover there
//   mission forward ALT_M SPEED_MPS START_S  hover until START_S after boot, then fly
//                                          forward (arming heading) at SPEED_MPS
//   mission waypoints ALT_M                a waypoint mission at ALT_M; the points follow:
//   waypoint X_M Y_M Z_M                   one point in the flow-odometry frame (Z_M 0:
//                                          the mission's altitude)
//   param list                             every flight parameter: value, unit, range
//   param get NAME                         one of them
//   param set NAME VALUE                   change one (on the ground only), refused
//                                          outside its range (fc/params.hpp's table)
// Missions end hovering where they end. The console answers every line with
// "ok ..." or "error: ..." naming what was wrong.
#include <cstddef>
#include <cstdint>

namespace fc::console {

enum class CommandKind : uint8_t {
  empty,
  arm,
  avoid,
  mission_hover,
  mission_forward,
  mission_waypoints,
  waypoint,
  param_list,
  param_get,
  param_set,
  invalid,
};

struct Command {
  CommandKind kind = CommandKind::empty;
  bool on = false;           // avoid
  float value[3] = {};       // numeric arguments in the order written
  const char* name = nullptr;  // param get/set: the NAME, inside the parsed line
  size_t name_len = 0;
  const char* error = nullptr;  // invalid: what was wrong (static text)
  const char* arg = nullptr;    // invalid: the word it was about, inside the parsed line, if any
  size_t arg_len = 0;
};

// Parses one line (without its end-of-line). Numbers: decimal floats with
// optional sign, fraction and exponent (decimal.hpp: 1, -0.5, 2.5E2, 1e-3).
Command parse_command(const char* line, size_t n);

}  // namespace fc::console
