#pragma once
// Ray against one shape in the shape's own frame (centred, axes aligned).
// The ray is o + t d with d unnormalised; results are in units of t.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <utility>

namespace rig::render::detail {

// The faces of a box [-h, h] that face a camera at o (at most three; none
// when o is inside the box). A ray from o can enter only through these. A
// face whose plane passes through the camera (within kEdgeOn_m) is seen
// edge-on, covers nothing, and would make 1/t = d/gap unstable: left out.
constexpr double kEdgeOn_m = 1e-9;
struct BoxFaces {
  int count = 0;
  int axis[3] = {};
  double value[3] = {};  // +h or -h along axis
};

inline BoxFaces faces_towards(const Eigen::Vector3d& o, const Eigen::Vector3d& h) {
  BoxFaces f;
  for (int i = 0; i < 3; ++i) {
    if (o[i] > h[i] + kEdgeOn_m || o[i] < -h[i] - kEdgeOn_m) {
      f.axis[f.count] = i;
      f.value[f.count] = o[i] > h[i] ? h[i] : -h[i];
      ++f.count;
    }
  }
  return f;
}

// Along one row of samples the ray direction is affine in the column
// coordinate u: d(u) = r + u du. The columns whose rays enter the box
// [-h, h] through its face (axis, value) form one interval, found from five
// linear inequalities in u; on it 1/t = inv_t0 + u inv_t1 (the face is a
// plane), so depth tests need no division per sample.
struct FaceSpan {
  double u_lo = 0.0, u_hi = 0.0;
  double inv_t0 = 0.0, inv_t1 = 0.0;
};

inline bool face_span(const Eigen::Vector3d& o, const Eigen::Vector3d& r, const Eigen::Vector3d& du,
                      const Eigen::Vector3d& h, int axis, double value, double u_min, double u_max, FaceSpan& out) {
  double lo = u_min, hi = u_max;
  bool empty = false;
  // Keeps the u where a + b u >= 0.
  auto keep = [&](double a, double b) {
    if (b > 0.0) {
      lo = std::max(lo, -a / b);
    } else if (b < 0.0) {
      hi = std::min(hi, -a / b);
    } else if (a < 0.0) {
      empty = true;
    }
  };
  const int i = axis;
  const double gap = value - o[i];
  const double sign = gap > 0.0 ? 1.0 : -1.0, dist = std::abs(gap);
  keep(sign * r[i], sign * du[i]);  // moving towards the face
  for (int a : {i == 0 ? 1 : 0, i == 2 ? 1 : 2}) {
    // -h_a <= o_a + gap d_a / d_i <= h_a, multiplied by sign * d_i >= 0.
    keep((o[a] + h[a]) * sign * r[i] + dist * r[a], (o[a] + h[a]) * sign * du[i] + dist * du[a]);
    keep((h[a] - o[a]) * sign * r[i] - dist * r[a], (h[a] - o[a]) * sign * du[i] - dist * du[a]);
  }
  if (empty || lo > hi) return false;
  out = {lo, hi, r[i] / gap, du[i] / gap};
  return true;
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
