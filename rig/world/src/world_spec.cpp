#include "rig/world/world_spec.hpp"

#include <array>
#include <cmath>
#include <set>
#include <sstream>

namespace rig::world {
namespace {

constexpr std::array<std::pair<TexturePattern, const char*>, 5> kPatternNames{{
    {TexturePattern::plain, "plain"},
    {TexturePattern::checker, "checker"},
    {TexturePattern::stripes, "stripes"},
    {TexturePattern::noise, "noise"},
    {TexturePattern::bricks, "bricks"},
}};

class Checker {
 public:
  explicit Checker(std::vector<std::string>& out) : out_(out) {}
  void range(const std::string& field, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
      std::ostringstream s;
      s << field << ": " << v << " is outside [" << lo << ", " << hi << "]";
      out_.push_back(s.str());
    }
  }
  void range3(const std::string& field, const Eigen::Vector3d& v, double lo, double hi) {
    for (int i = 0; i < 3; ++i) range(field + "[" + std::to_string(i) + "]", v[i], lo, hi);
  }
  void fail(const std::string& field, const std::string& what) { out_.push_back(field + ": " + what); }
  void texture(const std::string& field, const TextureSpec& t) {
    range(field + ".scale_m", t.scale_m, 1e-3, 100.0);
    range(field + ".dark_albedo", t.dark_albedo, 0.0, 1.0);
    range(field + ".light_albedo", t.light_albedo, 0.0, 1.0);
  }
  void shape(const std::string& field, ShapeKind kind, const Eigen::Vector3d& size) {
    range3(field + ".size_m", size, 1e-3, 100.0);
    if (kind == ShapeKind::cylinder && size.x() != size.y()) {
      fail(field + ".size_m", "a cylinder needs equal x and y (its diameter)");
    }
  }

 private:
  std::vector<std::string>& out_;
};

}  // namespace

bool texture_pattern_from_name(const std::string& name, TexturePattern& out) {
  for (const auto& [p, n] : kPatternNames) {
    if (name == n) {
      out = p;
      return true;
    }
  }
  return false;
}

const char* texture_pattern_name(TexturePattern pattern) {
  for (const auto& [p, n] : kPatternNames) {
    if (p == pattern) return n;
  }
  return "?";
}

std::vector<std::string> validate(const WorldSpec& spec) {
  std::vector<std::string> out;
  Checker c(out);
  c.range3("arena.size_m", spec.arena.size_m, 1e-3, 100.0);
  c.range("arena.wall_thickness_m", spec.arena.wall_thickness_m, 1e-3, 10.0);
  c.range("arena.friction", spec.arena.friction, 0.0, 2.0);
  c.texture("arena.floor_texture", spec.arena.floor_texture);
  c.texture("arena.wall_texture", spec.arena.wall_texture);
  c.texture("arena.ceiling_texture", spec.arena.ceiling_texture);
  c.range("step_s", spec.step_s, 1e-4, 0.01);
  c.range("gravity_mps2", spec.gravity_mps2, 0.0, 20.0);
  c.range("floor_impact_speed_mps", spec.floor_impact_speed_mps, 0.0, 100.0);

  std::set<std::string> names{"floor", "ceiling", "wall_north", "wall_south", "wall_east", "wall_west"};
  auto unique_name = [&](const std::string& field, const std::string& name) {
    if (name.empty()) {
      c.fail(field + ".name", "must not be empty");
    } else if (!names.insert(name).second) {
      c.fail(field + ".name", "'" + name + "' is used twice (or is an arena surface's name)");
    }
  };
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const auto& o = spec.obstacles[i];
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    unique_name(f, o.name);
    c.shape(f, o.shape, o.size_m);
    c.range3(f + ".center_m", o.center_m, -1000.0, 1000.0);
    c.texture(f + ".texture", o.texture);
  }
  for (size_t i = 0; i < spec.intruders.size(); ++i) {
    const auto& in = spec.intruders[i];
    const std::string f = "intruders[" + std::to_string(i) + "]";
    unique_name(f, in.name);
    c.shape(f, in.shape, in.size_m);
    c.texture(f + ".texture", in.texture);
    if (in.path.waypoints.empty()) c.fail(f + ".path", "needs at least one waypoint");
    for (size_t k = 1; k < in.path.waypoints.size(); ++k) {
      if (!(in.path.waypoints[k].t_s > in.path.waypoints[k - 1].t_s)) {
        c.fail(f + ".path[" + std::to_string(k) + "].t_s", "times along a path must increase");
      }
    }
  }
  const auto& v = spec.vehicle;
  c.range("vehicle.mass_kg", v.mass_kg, 1e-3, 20.0);
  c.range3("vehicle.inertia_kg_m2", v.inertia_kg_m2, 1e-7, 10.0);
  c.range3("vehicle.hull_size_m", v.hull_size_m, 1e-3, 3.0);
  c.range("vehicle.thrust_coefficient_n_per_rad2_s2", v.thrust_coefficient_n_per_rad2_s2, 1e-12, 1.0);
  c.range("vehicle.motor_time_constant_s", v.motor_time_constant_s, 0.0, 1.0);
  const Eigen::Vector3d half = spec.arena.size_m / 2.0;
  const Eigen::Vector3d p = spec.start.position_m;
  if (std::abs(p.x()) >= half.x() || std::abs(p.y()) >= half.y() || p.z() <= 0.0 || p.z() >= spec.arena.size_m.z()) {
    c.fail("start.position_m", "the vehicle must start inside the arena, above the floor");
  }
  return out;
}

}  // namespace rig::world
