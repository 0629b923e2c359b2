#pragma once
// Ray against one shape in the shape's own frame (centred, axes aligned).
// The ray is o + t d with d unnormalised; results are in units of t.
#include <Eigen/Core>
#include <cmath>
#include <utility>

namespace rig::render::detail {

// Nearest entry t > 0 into the box [-h, h], or a negative value for a miss
// (also when o is inside the box).
inline double ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h) {
  double t_near = -1e300, t_far = 1e300;
  for (int i = 0; i < 3; ++i) {
    const double inv = 1.0 / d[i];
    double t0 = (-h[i] - o[i]) * inv;
    double t1 = (h[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    t_near = t0 > t_near ? t0 : t_near;
    t_far = t1 < t_far ? t1 : t_far;
  }
  return (t_near <= t_far && t_near > 0.0) ? t_near : -1.0;
}

// Nearest t > 0 onto the cylinder x^2 + y^2 <= r^2, |z| <= half_h (caps
// included), or a negative value for a miss.
inline double ray_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double half_h) {
  double best = -1.0;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0.0) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0.0 && c > 0.0) {  // c > 0: the origin is outside the infinite cylinder
      const double t = (-b - std::sqrt(disc)) / a;
      const double z = o.z() + t * d.z();
      if (t > 0.0 && z >= -half_h && z <= half_h) best = t;
    }
  }
  if (d.z() != 0.0 && (o.z() > half_h || o.z() < -half_h)) {
    const double cap = o.z() > half_h ? half_h : -half_h;
    const double t = (cap - o.z()) / d.z();
    const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
    if (t > 0.0 && x * x + y * y <= r * r && (best < 0.0 || t < best)) best = t;
  }
  return best;
}

}  // namespace rig::render::detail
