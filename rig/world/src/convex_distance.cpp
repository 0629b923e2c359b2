#include "convex_distance.hpp"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <limits>

namespace rig::world::detail {

double convex_distance_m(const btConvexShape& a, const btTransform& ta, const btConvexShape& b,
                         const btTransform& tb) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&a, &b, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = ta;
  input.m_transformB = tb;
  btPointCollector result;
  gjk.getClosestPoints(input, result, nullptr);
  // No result happens only for degenerate shapes; report "unknown" as far
  // rather than as a collision.
  return result.m_hasResult ? static_cast<double>(result.m_distance) : std::numeric_limits<double>::infinity();
}

}  // namespace rig::world::detail
