#include "rig/world/path.hpp"

#include <algorithm>

namespace rig::world {

PathSpec PathSpec::constant_velocity(const Eigen::Vector3d& start, const Eigen::Vector3d& velocity_mps,
                                     double t0_s, double t1_s) {
  PathSpec p;
  p.waypoints.push_back({t0_s, start});
  p.waypoints.push_back({t1_s, start + velocity_mps * (t1_s - t0_s)});
  return p;
}

Eigen::Vector3d position_at(const PathSpec& path, double t_s) {
  const auto& w = path.waypoints;
  if (t_s <= w.front().t_s) return w.front().position_m;
  if (t_s >= w.back().t_s) return w.back().position_m;
  // First waypoint later than t_s; the segment is [it-1, it].
  const auto it = std::upper_bound(w.begin(), w.end(), t_s, [](double t, const Waypoint& p) { return t < p.t_s; });
  const Waypoint& a = *(it - 1);
  const Waypoint& b = *it;
  const double s = (t_s - a.t_s) / (b.t_s - a.t_s);
  return a.position_m + s * (b.position_m - a.position_m);
}

}  // namespace rig::world
