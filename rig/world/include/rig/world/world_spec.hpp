#pragma once
// What the world is made of, as plain data: the scenario loader (rig/scenario)
// fills these from YAML, the World builds Bullet bodies from them, and the
// renderer draws the very shapes the World built (World::scene()).
//
// Frames and units: world ENU (x east / forward along the arena, y north /
// left, z up), metres, seconds, radians. The floor's top face is z = 0 and the
// arena is centred on x = 0, y = 0. Body frame: x forward, y left, z up.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "rig/world/vehicle_params.hpp"

namespace rig::world {

// Surface appearance, used only by the renderer (Bullet ignores it).
enum class TexturePattern {
  plain,    // uniform albedo (light_albedo)
  checker,  // squares of side scale_m
  stripes,  // bands of width scale_m across the surface's first axis
  noise,    // value noise with cells of scale_m, seeded
  bricks,   // rows of bricks scale_m high, 2*scale_m long, offset every row
};

struct TextureSpec {
  TexturePattern pattern = TexturePattern::checker;
  double scale_m = 0.25;        // pattern period element, (0, 100]
  double dark_albedo = 0.15;    // reflectance of the dark part, [0, 1]
  double light_albedo = 0.85;   // reflectance of the light part, [0, 1]
  unsigned seed = 1;            // noise pattern only; same seed, same pattern
};

// Parses "plain" | "checker" | "stripes" | "noise" | "bricks"; false if unknown.
bool texture_pattern_from_name(const std::string& name, TexturePattern& out);
const char* texture_pattern_name(TexturePattern pattern);

// The room: a floor, four walls and (optionally) a ceiling, each a box
// outside the inner volume, so the vehicle flies inside
// [-size_x/2, size_x/2] x [-size_y/2, size_y/2] x [0, size_z].
struct ArenaSpec {
  Eigen::Vector3d size_m{10.0, 6.0, 3.0};  // inner extent x, y, z (height), each (0, 100]
  double wall_thickness_m = 0.2;           // (0, 10]
  bool ceiling = true;                     // closes the room (the camera sees it when pitched up)
  TextureSpec floor_texture{TexturePattern::noise, 0.2, 0.2, 0.7, 7};
  TextureSpec wall_texture{TexturePattern::checker, 0.5, 0.3, 0.8, 1};
  TextureSpec ceiling_texture{TexturePattern::plain, 1.0, 0.9, 0.9, 1};
  double friction = 0.6;                   // Bullet friction coefficient of every arena surface, [0, 2]
};

enum class ShapeKind {
  box,       // size_m = full extents along the object's x, y, z
  cylinder,  // axis along the object's z; size_m = (diameter, diameter, height); x and y must match
};

// A static obstacle: a box (a wall segment, a hanging panel, a crate) or an
// upright cylinder (a pole).
struct ObstacleSpec {
  std::string name;                 // unique within the world; names collision events
  ShapeKind shape = ShapeKind::box;
  Eigen::Vector3d center_m{0, 0, 0};  // ENU, centre of the shape
  Eigen::Vector3d size_m{0.5, 0.5, 0.5};  // see ShapeKind, each > 0
  double yaw_rad = 0.0;             // rotation about world z
  TextureSpec texture;
};

// Where a kinematic body is at each time: piecewise-linear between waypoints
// (times strictly increasing), holding the first point before its time and
// the last point after its time. One waypoint = a body standing still.
struct Waypoint {
  double t_s = 0.0;
  Eigen::Vector3d position_m{0, 0, 0};  // ENU, centre of the shape
};

struct PathSpec {
  std::vector<Waypoint> waypoints;
  // A path at constant velocity: at `start` until t0_s, then moving at
  // velocity_mps until t1_s, then holding.
  static PathSpec constant_velocity(const Eigen::Vector3d& start, const Eigen::Vector3d& velocity_mps,
                                    double t0_s, double t1_s);
};

// A dynamic intruder: a kinematic body driven along its path (it pushes the
// vehicle; nothing pushes it back).
struct IntruderSpec {
  std::string name;
  ShapeKind shape = ShapeKind::box;
  Eigen::Vector3d size_m{0.4, 0.4, 0.4};
  double yaw_rad = 0.0;
  PathSpec path;
  TextureSpec texture{TexturePattern::stripes, 0.1, 0.1, 0.9, 1};
};

// The vehicle's pose and motion at t = 0.
struct VehicleStart {
  Eigen::Vector3d position_m{0, 0, 0.05};  // ENU, centre of mass; hull must not overlap anything
  double yaw_rad = 0.0;                    // heading: 0 = body x along world +x
  Eigen::Vector3d velocity_mps{0, 0, 0};   // ENU
};

struct WorldSpec {
  ArenaSpec arena;
  std::vector<ObstacleSpec> obstacles;
  std::vector<IntruderSpec> intruders;
  VehicleParams vehicle;
  VehicleStart start;
  double step_s = 0.001;            // fixed physics step, [1e-4, 0.01]; one Bullet step per World::step()
  double gravity_mps2 = 9.80665;    // standard gravity (ISO 80000-3), [0, 20]
  // A touch of the floor is a collision event only when the vehicle comes
  // down faster than this (a landing is not a crash), m/s, [0, 100].
  double floor_impact_speed_mps = 1.0;
};

// Checks ranges and consistency (unique names, cylinder diameters, path times,
// start inside the arena); returns one message per problem naming the field
// ("obstacles[2].size_m: ..."). Empty when the spec is good.
std::vector<std::string> validate(const WorldSpec& spec);

}  // namespace rig::world
