#pragma once
// The Bullet world: the quadcopter as a rigid body in an indoor arena with
// static obstacles and kinematic intruders, stepped at a fixed step with no
// wall clock, so that the same spec and the same rotor inputs give
// bit-identical states.
//
// Per step the caller sets the rotor inputs (they hold until changed), then
// calls step(). The world applies each rotor's thrust along body +z at the
// rotor's hub and its reaction torque about body z, linear + quadratic drag
// against still air, rotational drag, gravity and contacts.
//
//   World world(spec);
//   world.set_rotor_thrusts({t1, t2, t3, t4});   // or set_rotor_loads / set_rotor_speed_commands
//   world.step();
//   TrueState s = world.true_state();
//   world.collisions(); world.min_clearance_m();
//
// Bullet stays behind this header (pimpl): users need not include Bullet or
// know its precision; rig_world alone links rig_bullet.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rig/world/scene.hpp"
#include "rig/world/world_spec.hpp"

namespace rig::world {

// One rotor's effect on the body.
struct RotorLoad {
  double thrust_n = 0.0;       // along body +z, >= 0
  double yaw_torque_nm = 0.0;  // reaction torque on the body about body +z (signed)
};

// The vehicle's true state (what the sensor emulators are driven from).
struct TrueState {
  double time_s = 0.0;
  Eigen::Vector3d position_m{0, 0, 0};    // centre of mass, ENU world
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d velocity_mps{0, 0, 0};  // ENU world
  Eigen::Vector3d angular_rate_body_rad_s{0, 0, 0};  // body frame (x fwd, y left, z up)
  // What an accelerometer at the centre of mass measures: (a - g) in body
  // axes, from the velocity change over the last step (contacts included);
  // +9.81 along body z when resting level.
  Eigen::Vector3d specific_force_body_mps2{0, 0, 0};
  double height_above_floor_m = 0.0;      // centre of mass above the floor's top face (z = 0)
  std::array<double, 4> rotor_speed_rad_s{};  // after the motor lag (0 when driven by thrusts)
  std::array<double, 4> rotor_thrust_n{};     // applied in the last step
};

struct CollisionEvent {
  double time_s = 0.0;       // time of the pose that touched
  std::string object;        // the other object's name
  ObjectRole role = ObjectRole::obstacle;
  double approach_speed_mps = 0.0;  // closing speed along the contact normal just before the touch
  Eigen::Vector3d point_m{0, 0, 0};  // a contact point, ENU world
};

struct ObjectClearance {
  std::string name;
  ObjectRole role = ObjectRole::obstacle;
  double min_m = std::numeric_limits<double>::infinity();  // over all steps so far; < 0 = penetration
  double time_s = 0.0;                                      // when the minimum occurred
};

class World {
 public:
  // Throws std::invalid_argument listing every problem validate(spec) finds.
  explicit World(const WorldSpec& spec);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Rotor inputs (hold until changed). Index order is VehicleParams::rotors.
  // Thrusts alone: each rotor's reaction torque follows from the params'
  // torque-per-thrust ratio and spin direction.
  void set_rotor_thrusts(const std::array<double, 4>& thrust_n);
  // Thrusts and torques computed elsewhere (an ESC/motor emulator that models its own lag).
  void set_rotor_loads(const std::array<RotorLoad, 4>& loads);
  // Commanded rotor speeds; the world applies the first-order motor lag
  // (motor_time_constant_s) and thrust = k_T w^2, torque = k_Q w^2.
  // Commands are clamped to [0, max_rotor_speed_rad_s].
  void set_rotor_speed_commands(const std::array<double, 4>& speed_rad_s);

  // Advances by spec().step_s: intruders move to their path position at the
  // new time, forces are applied, one Bullet step, then contacts and
  // clearances are evaluated.
  void step();

  double time_s() const;
  uint64_t step_count() const;
  TrueState true_state() const;

  // Every contact onset so far, in time order: any touch of a wall, the
  // ceiling, an obstacle or an intruder; a floor touch only when coming down
  // faster than spec().floor_impact_speed_mps.
  const std::vector<CollisionEvent>& collisions() const;
  // Minimum over all steps so far of the distance between the vehicle's hull
  // and any obstacle or intruder (walls, floor, ceiling excluded); negative
  // when they overlap; +inf with no obstacles or intruders. Exact to 0.1 mm
  // (an object is measured again only when it may have come that much closer).
  double min_clearance_m() const;
  // The same distance at the current step.
  double clearance_m() const;
  // Per obstacle and intruder, in spec order.
  const std::vector<ObjectClearance>& clearances() const;

  // Distance from a point on the vehicle along a body-frame direction to the
  // first surface (floor, walls, obstacles, intruders), or max_range_m if
  // none is nearer. For range sensors (the ultrasonic ranger, PX4Flow's sonar).
  double cast_ray_m(const Eigen::Vector3d& origin_body_m, const Eigen::Vector3d& direction_body,
                    double max_range_m) const;

  // Every shape but the vehicle, at the current time (read from Bullet).
  Scene scene() const;
  const WorldSpec& spec() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rig::world
