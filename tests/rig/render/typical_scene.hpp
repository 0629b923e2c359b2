#pragma once
// A typical arena for the renderer's benchmark and snapshot: the default
// 10 x 6 x 3 m room, the vehicle hovering at 1 m facing +x, a crate on the
// route, a pole on each side, a hanging panel above the route, a low box
// below it and an intruder crossing.
#include "rig/world/world.hpp"

namespace rig::render::testing {

inline world::WorldSpec typical_arena() {
  using namespace world;
  WorldSpec s;
  s.start.position_m = {-3.0, 0.0, 1.0};
  auto add = [&](const char* name, ShapeKind k, Eigen::Vector3d c, Eigen::Vector3d size, TextureSpec t) {
    ObstacleSpec o;
    o.name = name;
    o.shape = k;
    o.center_m = c;
    o.size_m = size;
    o.texture = t;
    s.obstacles.push_back(o);
  };
  add("crate", ShapeKind::box, {0.0, 0.0, 1.0}, {0.5, 0.5, 0.5}, {TexturePattern::checker, 0.125, 0.1, 0.9, 1});
  add("pole_left", ShapeKind::cylinder, {-1.0, 1.2, 1.5}, {0.12, 0.12, 3.0}, {TexturePattern::stripes, 0.05, 0.2, 0.8, 1});
  add("pole_right", ShapeKind::cylinder, {-0.5, -1.2, 1.5}, {0.12, 0.12, 3.0}, {TexturePattern::stripes, 0.05, 0.2, 0.8, 1});
  add("panel_above", ShapeKind::box, {1.5, 0.0, 1.8}, {0.1, 1.2, 0.6}, {TexturePattern::bricks, 0.1, 0.3, 0.9, 1});
  add("box_below", ShapeKind::box, {1.5, 0.0, 0.25}, {0.5, 1.2, 0.5}, {TexturePattern::noise, 0.1, 0.1, 0.9, 3});
  IntruderSpec in;
  in.name = "crossing";
  in.size_m = {0.3, 0.3, 0.3};
  in.path = PathSpec::constant_velocity({-1.5, 2.0, 1.0}, {0.0, -1.0, 0.0}, 0.0, 4.0);
  s.intruders.push_back(in);
  return s;
}

}  // namespace rig::render::testing
