#include "rig/trial/mission_console.hpp"

#include <cstdio>

namespace rig::trial {

std::string mission_console_lines(const scenario::Scenario& s) {
  char buf[160];
  std::string out = s.lgmd.avoidance ? "avoid on\n" : "avoid off\n";
  switch (s.mission.kind) {
    case scenario::MissionKind::hover:
      std::snprintf(buf, sizeof buf, "mission hover %.2f\n", s.mission.altitude_m);
      break;
    case scenario::MissionKind::forward:
      std::snprintf(buf, sizeof buf, "mission forward %.2f %.2f %.2f\n", s.mission.altitude_m,
                    s.mission.forward_speed_mps, s.mission.forward_start_s);
      break;
    case scenario::MissionKind::waypoints:
      // Waypoints go one per line after the header.
      std::snprintf(buf, sizeof buf, "mission waypoints %.2f\n", s.mission.altitude_m);
      out += buf;
      for (const auto& w : s.mission.waypoints_m) {
        std::snprintf(buf, sizeof buf, "waypoint %.2f %.2f %.2f\n", w[0], w[1], w[2]);
        out += buf;
      }
      buf[0] = '\0';
      break;
  }
  out += buf;
  out += "arm\n";
  return out;
}

}  // namespace rig::trial
