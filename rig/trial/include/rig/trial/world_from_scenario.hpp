#pragma once
// The scenario's scene as the Bullet world's spec: arena, obstacles,
// intruders, the vehicle (its file loaded here) and the take-off pose.
#include <string>
#include <vector>

#include "rig/world/world_spec.hpp"
#include "rig/scenario/scenario.hpp"

namespace rig::trial {

// Throws rig::world::VehicleFileError for a bad vehicle file.
world::WorldSpec world_spec_from(const scenario::Scenario& s);

}  // namespace rig::trial
