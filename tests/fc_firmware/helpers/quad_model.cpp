#include "helpers/quad_model.hpp"

#include <cmath>

namespace fc_test {

using emulators::esc_motor::EscMotor;
using emulators::esc_motor::Spin;

namespace {
V3 cross(const V3& a, const V3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 add(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 scale(const V3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr double kG = 9.80665;
}  // namespace

V3 Q4::rotate(const V3& v) const {
  const V3 u{x, y, z};
  const V3 t = scale(cross(u, v), 2.0);
  return add(add(v, scale(t, w)), cross(u, t));
}
V3 Q4::rotate_inverse(const V3& v) const { return Q4{w, -x, -y, -z}.rotate(v); }
double Q4::yaw() const { return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)); }

QuadModel::QuadModel(const QuadParams& p)
    : p_(p),
      motors_{EscMotor(Spin::clockwise), EscMotor(Spin::counter_clockwise), EscMotor(Spin::clockwise),
              EscMotor(Spin::counter_clockwise)} {}

void QuadModel::set_pulses(const std::array<uint16_t, 4>& pulse_us) {
  for (int i = 0; i < 4; ++i) motors_[i].set_pulse_us(pulse_us[i]);
}

void QuadModel::step(double dt) {
  const double a = p_.arm_m / std::sqrt(2.0);
  const double mx[4] = {a, a, -a, -a};
  const double my[4] = {a, -a, -a, a};
  double thrust = 0.0;
  V3 torque{};
  for (int i = 0; i < 4; ++i) {
    motors_[i].step(dt);
    const double f = motors_[i].thrust_n();
    thrust += f;
    torque.x += my[i] * f;
    torque.y -= mx[i] * f;
    torque.z += motors_[i].reaction_torque_nm();
  }
  // translation
  const V3 thrust_world = attitude.rotate({0, 0, thrust});
  V3 accel = scale(add(add(thrust_world, scale(velocity, -p_.drag_n_per_mps)), external_force_n), 1.0 / p_.mass_kg);
  accel.z -= kG;
  // the floor pushes back
  if (position.z <= 0.0 && accel.z < 0.0) {
    accel = {0, 0, 0};
    velocity = {0, 0, 0};
  }
  velocity = add(velocity, scale(accel, dt));
  position = add(position, scale(velocity, dt));
  if (position.z < 0.0) {
    position.z = 0.0;
    velocity = {0, 0, 0};
  }
  V3 f_world = accel;
  f_world.z += kG;
  specific_force_ = attitude.rotate_inverse(f_world);

  // rotation: Euler's equations, body frame
  const V3 iw{p_.ixx * rate.x, p_.iyy * rate.y, p_.izz * rate.z};
  const V3 gyro = cross(rate, iw);
  rate.x += (torque.x - gyro.x) / p_.ixx * dt;
  rate.y += (torque.y - gyro.y) / p_.iyy * dt;
  rate.z += (torque.z - gyro.z) / p_.izz * dt;
  if (position.z <= 0.0 && thrust < p_.mass_kg * kG) rate = {0, 0, 0};  // standing on its legs
  Q4& q = attitude;
  const Q4 dq{0, rate.x, rate.y, rate.z};
  const Q4 qd{q.w * dq.w - q.x * dq.x - q.y * dq.y - q.z * dq.z, q.w * dq.x + q.x * dq.w + q.y * dq.z - q.z * dq.y,
              q.w * dq.y - q.x * dq.z + q.y * dq.w + q.z * dq.x, q.w * dq.z + q.x * dq.y - q.y * dq.x + q.z * dq.w};
  q.w += 0.5 * dt * qd.w; q.x += 0.5 * dt * qd.x; q.y += 0.5 * dt * qd.y; q.z += 0.5 * dt * qd.z;
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  q.w /= n; q.x /= n; q.y /= n; q.z /= n;
}

}  // namespace fc_test
