#include "rig/trial/world_from_scenario.hpp"

#include <cmath>

#include "rig/world/vehicle_params_file.hpp"

namespace rig::trial {

namespace {

Eigen::Vector3d vec(const scenario::Vec3& v) { return {v[0], v[1], v[2]}; }

world::TextureSpec texture(const std::string& name, world::TextureSpec base) {
  // The scenario loader accepted only known names, so this cannot fail.
  world::texture_pattern_from_name(name, base.pattern);
  return base;
}

world::ShapeKind shape(scenario::ObstacleShape s) {
  return s == scenario::ObstacleShape::cylinder ? world::ShapeKind::cylinder
                                                : world::ShapeKind::box;
}

}  // namespace

world::WorldSpec world_spec_from(const scenario::Scenario& s) {
  world::WorldSpec w;
  w.arena.size_m = vec(s.arena.size_m);
  w.arena.floor_texture = texture(s.arena.floor_texture, w.arena.floor_texture);
  w.arena.wall_texture = texture(s.arena.wall_texture, w.arena.wall_texture);
  // Obstacles get the checker of the world's default texture at a scale that
  // gives edges a 99x72 camera resolves at a few metres.
  const world::TextureSpec object_base{world::TexturePattern::checker, 0.1, 0.1, 0.9, 1};
  unsigned seed = 11;
  for (const auto& o : s.obstacles) {
    world::ObstacleSpec ob;
    ob.name = o.name;
    ob.shape = shape(o.shape);
    ob.center_m = vec(o.center_m);
    ob.size_m = vec(o.size_m);
    ob.texture = texture(o.texture, object_base);
    ob.texture.seed = seed++;
    w.obstacles.push_back(ob);
  }
  for (const auto& in : s.intruders) {
    world::IntruderSpec is;
    is.name = in.name;
    is.shape = shape(in.shape);
    is.size_m = vec(in.size_m);
    is.texture = texture(in.texture, object_base);
    is.texture.seed = seed++;
    for (const auto& p : in.path) is.path.waypoints.push_back({p.t_s, vec(p.position_m)});
    w.intruders.push_back(is);
  }
  w.vehicle = world::load_vehicle_params(s.vehicle_file);
  // The scenario gives the take-off point on the floor; the world wants the
  // centre of mass, with the hull just clear of the floor.
  w.start.position_m = vec(s.mission.start_m);
  w.start.position_m.z() += w.vehicle.hull_size_m.z() / 2 + 0.005;
  w.start.yaw_rad = s.mission.start_yaw_deg * M_PI / 180.0;
  return w;
}

}  // namespace rig::trial
