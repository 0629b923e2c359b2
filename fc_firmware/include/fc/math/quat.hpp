#pragma once
// Unit quaternion for attitude: rotates body-frame vectors into the world
// frame (ENU world, body x forward, y left, z up; docs/architecture.md, "Conventions").
#include <cmath>

#include "fc/math/vec3.hpp"

namespace fc::math {

struct Quat {
  float w = 1.0f;
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;

  static Quat from_euler(float roll, float pitch, float yaw) {
    const float cr = std::cos(roll * 0.5f), sr = std::sin(roll * 0.5f);
    const float cp = std::cos(pitch * 0.5f), sp = std::sin(pitch * 0.5f);
    const float cy = std::cos(yaw * 0.5f), sy = std::sin(yaw * 0.5f);
    return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy};
  }

  Quat operator*(const Quat& o) const {
    return {w * o.w - x * o.x - y * o.y - z * o.z, w * o.x + x * o.w + y * o.z - z * o.y,
            w * o.y - x * o.z + y * o.w + z * o.x, w * o.z + x * o.y - y * o.x + z * o.w};
  }
  Quat conjugate() const { return {w, -x, -y, -z}; }

  void normalize() {
    const float n = std::sqrt(w * w + x * x + y * y + z * z);
    if (n > 0.0f) { w /= n; x /= n; y /= n; z /= n; }
    else { *this = Quat{}; }
  }

  // body -> world
  Vec3 rotate(const Vec3& v) const {
    const Vec3 u{x, y, z};
    const Vec3 t = 2.0f * cross(u, v);
    return v + w * t + cross(u, t);
  }
  // world -> body
  Vec3 rotate_inverse(const Vec3& v) const { return conjugate().rotate(v); }

  // q <- q * exp(omega * dt / 2): integrate a body-frame angular rate.
  void integrate(const Vec3& omega_body, float dt) {
    const Quat dq{0.0f, omega_body.x, omega_body.y, omega_body.z};
    const Quat qd = (*this) * dq;
    w += 0.5f * dt * qd.w; x += 0.5f * dt * qd.x; y += 0.5f * dt * qd.y; z += 0.5f * dt * qd.z;
    normalize();
  }

  float roll() const { return std::atan2(2.0f * (w * x + y * z), 1.0f - 2.0f * (x * x + y * y)); }
  float pitch() const { return std::asin(clamp(2.0f * (w * y - z * x), -1.0f, 1.0f)); }
  float yaw() const { return std::atan2(2.0f * (w * z + x * y), 1.0f - 2.0f * (y * y + z * z)); }
};

}  // namespace fc::math

namespace fc::math {

// The attitude whose body z axis points along thrust_dir (world, need not be
// unit) and whose heading is yaw: how a multirotor turns an acceleration
// demand into an attitude demand.
inline Quat attitude_from_thrust_and_yaw(const Vec3& thrust_dir, float yaw) {
  const float n = norm(thrust_dir);
  const Vec3 zb = n > 1e-6f ? thrust_dir / n : Vec3{0.0f, 0.0f, 1.0f};
  const Vec3 xc{std::cos(yaw), std::sin(yaw), 0.0f};
  Vec3 yb = cross(zb, xc);
  const float ny = norm(yb);
  yb = ny > 1e-6f ? yb / ny : Vec3{0.0f, 1.0f, 0.0f};
  const Vec3 xb = cross(yb, zb);
  // rotation matrix columns xb, yb, zb -> quaternion (Shepperd's method)
  const float m00 = xb.x, m11 = yb.y, m22 = zb.z;
  const float tr = m00 + m11 + m22;
  Quat q;
  if (tr > 0.0f) {
    const float s = std::sqrt(tr + 1.0f) * 2.0f;
    q = {0.25f * s, (yb.z - zb.y) / s, (zb.x - xb.z) / s, (xb.y - yb.x) / s};
  } else if (m00 > m11 && m00 > m22) {
    const float s = std::sqrt(1.0f + m00 - m11 - m22) * 2.0f;
    q = {(yb.z - zb.y) / s, 0.25f * s, (yb.x + xb.y) / s, (zb.x + xb.z) / s};
  } else if (m11 > m22) {
    const float s = std::sqrt(1.0f + m11 - m00 - m22) * 2.0f;
    q = {(zb.x - xb.z) / s, (yb.x + xb.y) / s, 0.25f * s, (zb.y + yb.z) / s};
  } else {
    const float s = std::sqrt(1.0f + m22 - m00 - m11) * 2.0f;
    q = {(xb.y - yb.x) / s, (zb.x + xb.z) / s, (zb.y + yb.z) / s, 0.25f * s};
  }
  q.normalize();
  return q;
}

}  // namespace fc::math
