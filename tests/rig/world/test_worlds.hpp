#pragma once
// Specs shared by the world tests: a 10 x 6 x 3 m arena with the default
// quad330 parameters, the vehicle hovering at 1 m in the middle.
#include "rig/world/world.hpp"

namespace rig::world::testing {

inline WorldSpec hover_spec() {
  WorldSpec s;
  s.start.position_m = {0.0, 0.0, 1.0};
  return s;
}

inline double hover_thrust(const WorldSpec& s) { return s.vehicle.hover_thrust_per_rotor_n(s.gravity_mps2); }

inline void hold_hover(World& w) {
  const double t = hover_thrust(w.spec());
  w.set_rotor_thrusts({t, t, t, t});
}

inline void run_for(World& w, double seconds) {
  const auto n = static_cast<int>(seconds / w.spec().step_s + 0.5);
  for (int i = 0; i < n; ++i) w.step();
}

inline ObstacleSpec box(const std::string& name, const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  ObstacleSpec o;
  o.name = name;
  o.center_m = center;
  o.size_m = size;
  return o;
}

}  // namespace rig::world::testing
