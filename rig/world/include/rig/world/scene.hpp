#pragma once
// What there is to see: every shape of the World except the vehicle, at its
// current pose, with its surface texture. World::scene() reads it from the
// Bullet collision shapes themselves, so the renderer draws exactly what the
// vehicle can hit (no second, hand-kept copy of the geometry).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "rig/world/world_spec.hpp"

namespace rig::world {

enum class ObjectRole { floor, wall, ceiling, obstacle, intruder };
const char* object_role_name(ObjectRole role);

struct SceneObject {
  std::string name;
  ObjectRole role = ObjectRole::obstacle;
  ShapeKind shape = ShapeKind::box;
  Eigen::Vector3d size_m{0, 0, 0};  // full extents, as ShapeKind describes
  Eigen::Vector3d position_m{0, 0, 0};  // ENU, centre of the shape
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // object -> world
  TextureSpec texture;
};

struct Scene {
  double time_s = 0.0;
  std::vector<SceneObject> objects;  // arena surfaces first, then obstacles, then intruders
};

}  // namespace rig::world
