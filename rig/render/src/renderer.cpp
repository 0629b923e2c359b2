#include "rig/render/renderer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "ray_shapes.hpp"
#include "rig/render/texture.hpp"

namespace rig::render {
namespace {

using world::ShapeKind;

constexpr double kNearPlane_m = 1e-3;
constexpr double kPi = 3.14159265358979323846;

// One scene object prepared for one frame: everything per ray is affine in
// the image coordinates (u, v), so the ray direction in the object's frame
// is d0 + u du + v dv.
struct Prepared {
  const world::SceneObject* object = nullptr;
  Eigen::Vector3d half{0, 0, 0};  // box half extents; cylinder (r, r, h/2)
  Eigen::Matrix3d to_world = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin{0, 0, 0};  // camera centre in the object's frame
  Eigen::Vector3d d0{0, 0, 0}, du{0, 0, 0}, dv{0, 0, 0};
  double u_lo = 0, u_hi = 0, v_lo = 0, v_hi = 0;  // image rectangle the object can cover
  double shade_by_face[6] = {};  // box: light factor of faces -x, +x, -y, +y, -z, +z
  detail::BoxFaces faces;        // box: the faces turned towards the camera
  // Per face in `faces`, what shade() needs: the two in-plane axes and the
  // light factor (hoisted out of the per-sample loop, same values).
  int face_a1[3] = {}, face_a2[3] = {};
  double face_light[3] = {};
  // Cylinder: the cap test's thresholds, hh (1 - 1e-9) and r r (1 - 1e-9).
  double cap_z = 0.0, cap_r2 = 0.0;
  TextureSampler texture;
};


double light_factor(const CameraParams& cam, const Eigen::Vector3d& light, const Eigen::Vector3d& n_world) {
  return cam.ambient + (1.0 - cam.ambient) * (0.5 + 0.5 * n_world.dot(light));
}

// The image rectangle covered by the object's bounding box, clipped to the
// part in front of the camera; false when nothing of it is in front.
bool image_bounds(const Prepared& p, const Eigen::Matrix3d& object_to_camera, const Eigen::Vector3d& center_camera,
                  const CameraParams& cam, double& u_lo, double& u_hi, double& v_lo, double& v_hi) {
  Eigen::Vector3d corner[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1) ? p.half.x() : -p.half.x(), (i & 2) ? p.half.y() : -p.half.y(),
                                (i & 4) ? p.half.z() : -p.half.z());
    corner[i] = center_camera + object_to_camera * local;
  }
  const double f = cam.focal_px(), cx = 0.5 * cam.width_px, cy = 0.5 * cam.height_px;
  u_lo = v_lo = std::numeric_limits<double>::infinity();
  u_hi = v_hi = -std::numeric_limits<double>::infinity();
  bool any = false;
  auto add = [&](const Eigen::Vector3d& q) {
    const double u = cx - f * q.y() / q.x(), v = cy - f * q.z() / q.x();
    u_lo = std::min(u_lo, u), u_hi = std::max(u_hi, u);
    v_lo = std::min(v_lo, v), v_hi = std::max(v_hi, v);
    any = true;
  };
  for (int i = 0; i < 8; ++i) {
    if (corner[i].x() >= kNearPlane_m) add(corner[i]);
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int j = i | bit;
      if (j == i) continue;  // each edge once: from the corner without the bit
      const Eigen::Vector3d& a = corner[i];
      const Eigen::Vector3d& b = corner[j];
      if ((a.x() >= kNearPlane_m) != (b.x() >= kNearPlane_m)) {
        const double s = (kNearPlane_m - a.x()) / (b.x() - a.x());
        add(a + s * (b - a));
      }
    }
  }
  // One pixel of slack against rounding at the silhouette.
  u_lo -= 1.0, v_lo -= 1.0, u_hi += 1.0, v_hi += 1.0;
  return any && u_hi >= 0.0 && v_hi >= 0.0 && u_lo <= cam.width_px && v_lo <= cam.height_px;
}

std::vector<Prepared> prepare(const world::Scene& scene, const Pose& cam_pose, const CameraParams& cam) {
  const Eigen::Matrix3d r_cam = cam_pose.orientation.toRotationMatrix();
  const double f = cam.focal_px();
  const Eigen::Vector3d d0_cam(1.0, 0.5 * cam.width_px / f, 0.5 * cam.height_px / f);
  const Eigen::Vector3d du_cam(0.0, -1.0 / f, 0.0), dv_cam(0.0, 0.0, -1.0 / f);
  const Eigen::Vector3d light = cam.light_towards.normalized();
  std::vector<Prepared> out;
  out.reserve(scene.objects.size());
  for (const auto& o : scene.objects) {
    Prepared p;
    p.object = &o;
    p.half = o.size_m / 2.0;
    p.to_world = o.orientation.toRotationMatrix();
    const Eigen::Matrix3d to_object = p.to_world.transpose();
    p.origin = to_object * (cam_pose.position_m - o.position_m);
    const Eigen::Matrix3d cam_to_object = to_object * r_cam;
    p.d0 = cam_to_object * d0_cam;
    p.du = cam_to_object * du_cam;
    p.dv = cam_to_object * dv_cam;
    const Eigen::Matrix3d object_to_camera = cam_to_object.transpose();
    if (!image_bounds(p, object_to_camera, -(object_to_camera * p.origin), cam, p.u_lo, p.u_hi, p.v_lo, p.v_hi)) {
      continue;
    }
    if (o.shape == ShapeKind::box) {
      p.faces = detail::faces_towards(p.origin, p.half);
      if (p.faces.count == 0) continue;  // the camera is inside it
    }
    for (int k = 0; k < 6; ++k) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[k / 2] = (k % 2) ? 1.0 : -1.0;
      p.shade_by_face[k] = light_factor(cam, light, p.to_world * n);
    }
    for (int k = 0; k < p.faces.count; ++k) {
      const int axis = p.faces.axis[k];
      p.face_a1[k] = axis == 0 ? 1 : 0;
      p.face_a2[k] = axis == 2 ? 1 : 2;
      p.face_light[k] = p.shade_by_face[2 * axis + (p.faces.value[k] > 0.0 ? 1 : 0)];
    }
    p.cap_z = p.half.z() * (1.0 - 1e-9);
    p.cap_r2 = p.half.x() * p.half.x() * (1.0 - 1e-9);
    p.texture = TextureSampler(o.texture);
    out.push_back(p);
  }
  return out;
}

// Grey level in [0, 1] of a hit at 1/t = inv_t along the ray
// p.origin + t (row_d + u p.du) (face: boxes, index into p.faces). t and the
// hit point are computed only when the value depends on them, each with the
// same operations as ever, so the grey is bit for bit the same.
double shade_box(const Prepared& p, double inv_t, const Eigen::Vector3d& row_d, double u, int face) {
  if (p.texture.constant()) return p.texture(0.0, 0.0) * p.face_light[face];
  const double t = 1.0 / inv_t;
  const int a1 = p.face_a1[face], a2 = p.face_a2[face];
  const double q1 = p.origin[a1] + t * (row_d[a1] + u * p.du[a1]);
  const double q2 = p.origin[a2] + t * (row_d[a2] + u * p.du[a2]);
  return p.texture(q1 + p.half[a1], q2 + p.half[a2]) * p.face_light[face];
}

double shade_cylinder(const Prepared& p, double inv_t, const Eigen::Vector3d& row_d, double u, const CameraParams& cam,
                      const Eigen::Vector3d& light) {
  const Eigen::Vector3d d = row_d + u * p.du;
  const Eigen::Vector3d q = p.origin + (1.0 / inv_t) * d;
  const double r = p.half.x(), hh = p.half.z();
  Eigen::Vector3d n_local;
  double g = 0.0;
  if (std::abs(q.z()) >= p.cap_z && q.x() * q.x() + q.y() * q.y() < p.cap_r2) {
    n_local = {0.0, 0.0, q.z() > 0.0 ? 1.0 : -1.0};
    g = p.texture(q.x() + r, q.y() + r);
  } else {
    n_local = Eigen::Vector3d(q.x(), q.y(), 0.0) / r;
    g = p.texture.constant() ? p.texture(0.0, 0.0) : p.texture((std::atan2(q.y(), q.x()) + kPi) * r, q.z() + hh);
  }
  return g * light_factor(cam, light, p.to_world * n_local);
}

}  // namespace

void validate(const CameraParams& c) {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("camera." + what);
  };
  check(c.width_px >= 8 && c.width_px <= 2048, "width_px: must be in [8, 2048]");
  check(c.height_px >= 8 && c.height_px <= 2048, "height_px: must be in [8, 2048]");
  check(c.horizontal_fov_rad > 0.0 && c.horizontal_fov_rad < 3.0, "horizontal_fov_rad: must be in (0, 3)");
  check(c.supersampling >= 1 && c.supersampling <= 8, "supersampling: must be in [1, 8]");
  check(c.ambient >= 0.0 && c.ambient <= 1.0, "ambient: must be in [0, 1]");
  check(c.light_towards.norm() > 0.0, "light_towards: must not be zero");
  check(std::abs(c.mount_pitch_rad) <= 1.5, "mount_pitch_rad: must be in [-1.5, 1.5]");
}

namespace {

// The first column c in [0, width] whose sample u = c + u_offset passes
// `passes` (width if none), for a test that, once passed, passes for every
// later column: a binary search, evaluating the test on the same u the
// sample loop computes.
template <class Test>
int first_column(int width, double u_offset, Test passes) {
  int fails = -1, holds = width;  // at(-1) taken as failing, at(width) as holding
  while (holds - fails > 1) {
    const int mid = fails + (holds - fails) / 2;
    if (passes(static_cast<double>(mid) + u_offset)) {
      holds = mid;
    } else {
      fails = mid;
    }
  }
  return holds;
}

// Renders rows [row_begin, row_end) taken one at a time from `next_row`, so
// several threads can share one image: every row is computed from the
// prepared objects alone, the same way on any thread, so the bytes do not
// depend on how the rows were split.
void render_rows(const std::vector<Prepared>& objects, const CameraParams& cam, const Eigen::Vector3d& light,
                 std::atomic<int>& next_row, cv::Mat& gray_out) {
  // s^2 samples per pixel in an N-rooks pattern: sample (i, j) of the s x s
  // grid sits in that grid cell but on its own column and its own row of the
  // s^2 x s^2 sub-grid, so a horizontal or vertical edge crosses one sample
  // at a time (1/s^2 of a pixel per step) instead of a whole row of s.
  const int s = cam.supersampling;
  const int n = s * s;
  const double scale = 255.0 / n;
  std::vector<double> row_sum(cam.width_px);
  // Per row of samples: the ray direction d0 + v dv of every object, the
  // column spans of every box face in view, and the cylinders (tested per
  // sample).
  struct Span {
    detail::FaceSpan span;
    const Prepared* object;
    const Eigen::Vector3d* row_d;
    int face;
  };
  struct Cylinder {
    const Prepared* object;
    const Eigen::Vector3d* row_d;
  };
  std::vector<Eigen::Vector3d> row_d(objects.size());
  // Which spans cover which columns: span k covers the columns [begin,
  // end) exactly where the test u_lo <= u <= u_hi passes (u grows with the
  // column, so they are one run), found once per row of samples instead of
  // per sample; bit k of starts[col] / ends[col] turns it on / off. The
  // nearest face is then searched among the covering spans alone, still in
  // span order (ties go to the first, as before). Up to 64 spans; more
  // (never in practice) are tested one by one as before.
  const int width = cam.width_px;
  std::vector<uint64_t> starts(width + 1), ends(width + 1);
  std::vector<Span> spans;
  std::vector<Cylinder> cylinders;
  spans.reserve(3 * objects.size());
  cylinders.reserve(objects.size());
  for (int row = next_row.fetch_add(1); row < cam.height_px; row = next_row.fetch_add(1)) {
    std::fill(row_sum.begin(), row_sum.end(), 0.0);
    for (int sample = 0; sample < n; ++sample) {
      const int gi = sample / s, gj = sample % s;
      const double u_offset = (gi * s + gj + 0.5) / n;
      const double v = row + (gj * s + gi + 0.5) / n;
      spans.clear();
      cylinders.clear();
      for (size_t k_obj = 0; k_obj < objects.size(); ++k_obj) {
        const Prepared& p = objects[k_obj];
        if (v < p.v_lo || v > p.v_hi) continue;
        Eigen::Vector3d& d = row_d[k_obj];
        d = p.d0 + v * p.dv;
        if (p.object->shape != ShapeKind::box) {
          cylinders.push_back({&p, &d});
          continue;
        }
        for (int k = 0; k < p.faces.count; ++k) {
          Span sp{{}, &p, &d, k};
          if (detail::face_span(p.origin, d, p.du, p.half, p.faces.axis[k], p.faces.value[k],
                                std::max(0.0, p.u_lo), std::min<double>(cam.width_px, p.u_hi), sp.span)) {
            spans.push_back(sp);
          }
        }
      }
      const bool by_mask = spans.size() <= 64;
      if (by_mask) {
        std::fill(starts.begin(), starts.end(), 0);
        std::fill(ends.begin(), ends.end(), 0);
        for (size_t k = 0; k < spans.size(); ++k) {
          const int begin = first_column(width, u_offset, [&](double u) { return !(u < spans[k].span.u_lo); });
          const int end = first_column(width, u_offset, [&](double u) { return u > spans[k].span.u_hi; });
          if (begin < end) starts[begin] |= uint64_t{1} << k, ends[end] |= uint64_t{1} << k;
        }
      }
      uint64_t covering = 0;
      for (int col = 0; col < cam.width_px; ++col) {
        const double u = col + u_offset;
        // Nearest = largest 1/t. t is comparable across objects: every
        // frame maps the same camera ray with the same length.
        double best_inv_t = 0.0;
        const Prepared* best = nullptr;
        const Eigen::Vector3d* best_row_d = nullptr;
        int best_face = -1;
        if (by_mask) {
          covering = (covering | starts[col]) & ~ends[col];
          for (uint64_t left = covering; left != 0; left &= left - 1) {
            const Span& sp = spans[static_cast<size_t>(__builtin_ctzll(left))];
            const double inv_t = sp.span.inv_t0 + u * sp.span.inv_t1;
            if (inv_t > best_inv_t) best_inv_t = inv_t, best = sp.object, best_row_d = sp.row_d, best_face = sp.face;
          }
        } else {
          for (const Span& sp : spans) {
            if (u < sp.span.u_lo || u > sp.span.u_hi) continue;
            const double inv_t = sp.span.inv_t0 + u * sp.span.inv_t1;
            if (inv_t > best_inv_t) best_inv_t = inv_t, best = sp.object, best_row_d = sp.row_d, best_face = sp.face;
          }
        }
        for (const Cylinder& c : cylinders) {
          const Prepared* p = c.object;
          if (u < p->u_lo || u > p->u_hi) continue;
          const double t = detail::ray_cylinder(p->origin, *c.row_d + u * p->du, p->half.x(), p->half.z());
          if (t > 0.0 && t * best_inv_t < 1.0) best_inv_t = 1.0 / t, best = p, best_row_d = c.row_d, best_face = -1;
        }
        if (best) {
          row_sum[col] += best_face >= 0 ? shade_box(*best, best_inv_t, *best_row_d, u, best_face)
                                         : shade_cylinder(*best, best_inv_t, *best_row_d, u, cam, light);
        }
      }
    }
    auto* out = gray_out.ptr<uint8_t>(row);
    for (int col = 0; col < cam.width_px; ++col) {
      const double g = row_sum[col] * scale + 0.5;
      out[col] = static_cast<uint8_t>(g < 0.0 ? 0.0 : (g > 255.0 ? 255.0 : g));
    }
  }
}

// Helper threads that render rows alongside the caller. In a trial both
// firmware processes wait while the rig renders, so the machine's other
// core is free. Started on the first frame (not at static initialisation:
// the rig forks its firmware processes first), and at most one frame at a
// time: render_scene() calls are serialised.
class RowWorkers {
 public:
  static RowWorkers& instance() {
    static RowWorkers workers;
    return workers;
  }

  void render(const std::vector<Prepared>& objects, const CameraParams& cam, const Eigen::Vector3d& light,
              cv::Mat& gray_out) {
    std::lock_guard<std::mutex> one_frame(frame_mutex_);
    std::atomic<int> next_row{0};
    if (threads_.empty()) {
      render_rows(objects, cam, light, next_row, gray_out);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = Job{&objects, &cam, &light, &next_row, &gray_out};
      ++generation_;
      busy_ = threads_.size();
    }
    wake_.notify_all();
    render_rows(objects, cam, light, next_row, gray_out);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
  }

  ~RowWorkers() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }

 private:
  struct Job {
    const std::vector<Prepared>* objects;
    const CameraParams* cam;
    const Eigen::Vector3d* light;
    std::atomic<int>* next_row;
    cv::Mat* out;
  };

  RowWorkers() {
    const unsigned cores = std::thread::hardware_concurrency();
    const unsigned helpers = cores > 1 ? std::min(cores, 4u) - 1 : 0;
    for (unsigned i = 0; i < helpers; ++i) threads_.emplace_back([this] { run(); });
  }

  void run() {
    uint64_t seen = 0;
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        job = job_;
      }
      render_rows(*job.objects, *job.cam, *job.light, *job.next_row, *job.out);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        --busy_;
      }
      done_.notify_one();
    }
  }

  std::mutex frame_mutex_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  Job job_{};
  uint64_t generation_ = 0;
  size_t busy_ = 0;
  bool stop_ = false;
};

}  // namespace

void render_scene(const world::Scene& scene, const Pose& camera_pose_world, const CameraParams& cam,
                  cv::Mat& gray_out) {
  gray_out.create(cam.height_px, cam.width_px, CV_8UC1);
  const std::vector<Prepared> objects = prepare(scene, camera_pose_world, cam);
  const Eigen::Vector3d light = cam.light_towards.normalized();
  RowWorkers::instance().render(objects, cam, light, gray_out);
}

Renderer::Renderer(const world::World& world, CameraParams camera) : world_(&world), camera_(std::move(camera)) {
  validate(camera_);
}

cv::Mat Renderer::render(const Pose& vehicle_pose) const { return render_from_camera(camera_pose(vehicle_pose, camera_)); }

cv::Mat Renderer::render(const world::TrueState& state) const {
  return render(Pose{state.position_m, state.attitude});
}

cv::Mat Renderer::render_from_camera(const Pose& camera_pose_world) const {
  cv::Mat out;
  render_scene(world_->scene(), camera_pose_world, camera_, out);
  return out;
}

void Renderer::render_into(const Pose& vehicle_pose, cv::Mat& gray_out) const {
  render_scene(world_->scene(), camera_pose(vehicle_pose, camera_), camera_, gray_out);
}

}  // namespace rig::render
