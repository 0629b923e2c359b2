#pragma once
// Evaluating an intruder's path (PathSpec) at a time.
#include <Eigen/Core>

#include "rig/world/world_spec.hpp"

namespace rig::world {

// Position on the path at t_s: linear between the two waypoints around t_s,
// the first waypoint before it starts, the last after it ends. The path must
// have at least one waypoint with strictly increasing times (validate()).
Eigen::Vector3d position_at(const PathSpec& path, double t_s);

}  // namespace rig::world
