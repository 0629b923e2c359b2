#pragma once
// A rigid-body quadcopter for the FC's closed-loop unit tests, in-process and
// without Bullet (whole trials fly rig/world's Bullet vehicle): four ESC/motor emulators on an X frame, gravity, linear air
// drag, a flat floor at z = 0. Double precision, fixed 1 kHz steps. The
// "true" vehicle deliberately differs a little from the FC's parameter
// table (mass, inertia, drag) so the tests show the loops are robust to it.
#include <array>

#include "emulators/esc_motor/esc_motor.hpp"

namespace fc_test {

struct V3 {
  double x = 0, y = 0, z = 0;
};

struct Q4 {  // body -> world
  double w = 1, x = 0, y = 0, z = 0;
  V3 rotate(const V3& v) const;
  V3 rotate_inverse(const V3& v) const;
  double yaw() const;
};

struct QuadParams {
  double mass_kg = 1.05;
  double ixx = 0.0085, iyy = 0.0085, izz = 0.015;
  double arm_m = 0.165;
  double drag_n_per_mps = 0.25;
};

class QuadModel {
 public:
  explicit QuadModel(const QuadParams& p = {});
  void set_pulses(const std::array<uint16_t, 4>& pulse_us);
  void step(double dt);

  V3 position, velocity, rate;  // world, world, body
  Q4 attitude;
  V3 specific_force_body() const { return specific_force_; }
  bool on_ground() const { return position.z <= 0.0 && velocity.z <= 0.0; }
  const QuadParams& params() const { return p_; }
  V3 external_force_n{};  // a push (wind gust) for tests

 private:
  QuadParams p_;
  std::array<emulators::esc_motor::EscMotor, 4> motors_;
  V3 specific_force_{0, 0, 9.80665};
};

}  // namespace fc_test
