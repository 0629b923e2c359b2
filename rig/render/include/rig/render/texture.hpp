#pragma once
// Surface patterns: albedo as a pure function of the surface coordinates, so
// the same point always has the same grey (no state, no random generator).
#include "rig/world/world_spec.hpp"

namespace rig::render {

// Albedo in [0, 1] at surface coordinates (u_m, v_m), metres along the
// surface's two axes, from one of its corners.
double albedo(const world::TextureSpec& texture, double u_m, double v_m);

}  // namespace rig::render
