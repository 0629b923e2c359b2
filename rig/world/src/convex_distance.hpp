#pragma once
// Signed distance between two convex Bullet shapes (GJK when apart, EPA when
// overlapping). Internal to rig_world: includes Bullet.
#include <btBulletCollisionCommon.h>

namespace rig::world::detail {

// Distance between the shapes' surfaces (margins included), m; negative is
// the penetration depth.
double convex_distance_m(const btConvexShape& a, const btTransform& ta, const btConvexShape& b,
                         const btTransform& tb);

}  // namespace rig::world::detail
