#pragma once
// The detector camera: a pinhole on the vehicle looking forward along body x.
//
// Camera frame = body axes (x forward along the optical axis, y left, z up),
// rotated by the mount pitch. Image: column u grows to the right (towards
// body -y), row v grows downwards (towards body -z); pixel (c, r) covers
// u in [c, c+1), v in [r, r+1); the optical axis meets the image at
// (width/2, height/2). So the left half of the image sees body +y.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace rig::render {

struct Pose {
  Eigen::Vector3d position_m{0, 0, 0};                            // ENU world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // frame -> world
};

struct CameraParams {
  int width_px = 99;    // [8, 2048]; 99 x 72 is the detector's LGMD input size
  int height_px = 72;   // [8, 2048]
  // Horizontal field of view, rad, (0, 3). Assumed 60 deg: an OV7670 with
  // its usual 3.6 mm M12 lens gives about 55-65 deg horizontally.
  double horizontal_fov_rad = 60.0 * 3.14159265358979323846 / 180.0;
  Eigen::Vector3d mount_position_body_m{0.10, 0.0, 0.0};  // optical centre, body frame
  double mount_pitch_rad = 0.0;  // optical axis above body x (positive = looking up), [-1.5, 1.5]
  // Supersampling s, [1, 8]: s^2 samples per pixel in an N-rooks pattern
  // (each sample on its own column and row of an s^2 x s^2 sub-grid), so an
  // edge moves in steps of 1/s^2 pixel instead of jumping a whole pixel and
  // an approaching object grows smoothly for the LGMD. 2 keeps a 99x72 frame
  // under a millisecond (rig-render-bench); 3 costs about twice that.
  int supersampling = 2;
  // Shading: grey = albedo * (ambient + (1 - ambient) * (0.5 + 0.5 n.l)), a
  // "half-Lambert" light so that every face orientation has its own
  // brightness (edges between faces are visible) and nothing is black.
  double ambient = 0.3;                                  // [0, 1]
  Eigen::Vector3d light_towards{0.3, 0.5, 0.8};          // direction to the light, world; normalised on use
  double fps = 30.0;  // frame rate the caller renders at (informational; the renderer is stateless in time)

  // Focal length in pixels.
  double focal_px() const;
};

// The camera's pose for a vehicle pose (body -> world).
Pose camera_pose(const Pose& vehicle, const CameraParams& camera);

// Where a world point appears in the image (u = column, v = row, continuous),
// or nothing if it is not in front of the camera.
std::optional<Eigen::Vector2d> project(const Pose& camera_pose_world, const CameraParams& camera,
                                       const Eigen::Vector3d& point_world_m);

// The (unnormalised) camera-frame direction through image point (u, v): (1, (cx-u)/f, (cy-v)/f).
Eigen::Vector3d ray_direction_camera(const CameraParams& camera, double u, double v);

}  // namespace rig::render
