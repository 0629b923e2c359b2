#pragma once
// The quadcopter as a rigid body with four rotors: one parameter table. The
// assumed values, with their units and sources, live in
// fixtures/vehicles/quad330.yaml (load_vehicle_params reads it); the defaults
// here are the same numbers so a test can build a vehicle without a file.
#include <Eigen/Core>
#include <array>

namespace rig::world {

constexpr int kRotorCount = 4;

// Seen from above: ccw = counter-clockwise, so the rotor's angular velocity
// points along body +z and its drag torque on the body points along -z.
enum class RotorSpin { ccw, cw };

struct RotorSpec {
  Eigen::Vector3d position_m{0, 0, 0};  // hub, body frame from the centre of mass
  RotorSpin spin = RotorSpin::ccw;
};

struct VehicleParams {
  double mass_kg = 1.0;                                  // (0, 20]
  Eigen::Vector3d inertia_kg_m2{0.0070, 0.0070, 0.0125};  // principal, body x, y, z, each > 0
  Eigen::Vector3d hull_size_m{0.44, 0.44, 0.10};         // collision box, full extents, centred on the CoM
  // ArduPilot QUAD X order: 1 front-right ccw, 2 rear-left ccw, 3 front-left cw, 4 rear-right cw;
  // arms at 45 deg, 0.165 m (half the 0.33 m motor-to-motor diagonal).
  std::array<RotorSpec, kRotorCount> rotors{{
      {{0.11667, -0.11667, 0.0}, RotorSpin::ccw},
      {{-0.11667, 0.11667, 0.0}, RotorSpin::ccw},
      {{0.11667, 0.11667, 0.0}, RotorSpin::cw},
      {{-0.11667, -0.11667, 0.0}, RotorSpin::cw},
  }};
  double thrust_coefficient_n_per_rad2_s2 = 5.82e-6;   // thrust = k_T * w^2
  double torque_coefficient_nm_per_rad2_s2 = 7.7e-8;   // drag torque = k_Q * w^2
  double max_rotor_speed_rad_s = 950.0;                // (0, 1e4]
  double motor_time_constant_s = 0.04;                 // first-order lag of rotor speed, [0, 1]
  Eigen::Vector3d linear_drag_n_s_per_m{0.25, 0.25, 0.35};      // body axes, >= 0
  Eigen::Vector3d quadratic_drag_n_s2_per_m2{0.012, 0.012, 0.03};  // body axes, >= 0
  Eigen::Vector3d rotational_drag_nm_s_per_rad{0.002, 0.002, 0.003};  // body axes, >= 0
  double friction = 0.5;      // Bullet friction coefficient of the hull, [0, 2]
  double restitution = 0.0;   // Bullet restitution of the hull, [0, 1]

  // Drag torque on the rotor per newton of its thrust (k_Q / k_T), m.
  double torque_per_thrust_m() const {
    return torque_coefficient_nm_per_rad2_s2 / thrust_coefficient_n_per_rad2_s2;
  }
  // Per-rotor thrust that holds the vehicle still against gravity g, N.
  double hover_thrust_per_rotor_n(double gravity_mps2) const {
    return mass_kg * gravity_mps2 / kRotorCount;
  }
};

}  // namespace rig::world
