#include "rig/render/camera.hpp"

#include <cmath>

namespace rig::render {

double CameraParams::focal_px() const { return 0.5 * width_px / std::tan(0.5 * horizontal_fov_rad); }

Pose camera_pose(const Pose& vehicle, const CameraParams& camera) {
  Pose p;
  p.position_m = vehicle.position_m + vehicle.orientation * camera.mount_position_body_m;
  // Rotating about body +y by a positive angle tips x down towards -z, so looking up is -pitch.
  p.orientation = vehicle.orientation * Eigen::AngleAxisd(-camera.mount_pitch_rad, Eigen::Vector3d::UnitY());
  return p;
}

std::optional<Eigen::Vector2d> project(const Pose& camera_pose_world, const CameraParams& camera,
                                       const Eigen::Vector3d& point_world_m) {
  const Eigen::Vector3d p = camera_pose_world.orientation.conjugate() * (point_world_m - camera_pose_world.position_m);
  if (p.x() <= 0.0) return std::nullopt;
  const double f = camera.focal_px();
  return Eigen::Vector2d(0.5 * camera.width_px - f * p.y() / p.x(), 0.5 * camera.height_px - f * p.z() / p.x());
}

Eigen::Vector3d ray_direction_camera(const CameraParams& camera, double u, double v) {
  const double f = camera.focal_px();
  return {1.0, (0.5 * camera.width_px - u) / f, (0.5 * camera.height_px - v) / f};
}

}  // namespace rig::render
