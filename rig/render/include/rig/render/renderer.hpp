#pragma once
// Renders what the detector camera sees: a ray caster over the World's own
// shapes (World::scene(): arena boxes, obstacle boxes and cylinders,
// intruders at their current positions), with per-surface textures and
// half-Lambert shading, supersampled, into an 8-bit grey image.
//
//   Renderer r(world, camera);
//   cv::Mat img = r.render(world.true_state());   // CV_8UC1, height_px x width_px
//
// Deterministic: single-threaded, fixed sample order, no random state; the
// same scene and pose give the same bytes.
#include <opencv2/core.hpp>
#include <vector>

#include "rig/render/camera.hpp"
#include "rig/world/scene.hpp"
#include "rig/world/world.hpp"

namespace rig::render {

// Throws std::invalid_argument naming the bad field ("camera.width_px: ...").
void validate(const CameraParams& camera);

// The core: renders `scene` seen from `camera_pose_world` into `gray_out`
// (re-allocated only when its size or type differ). A camera inside a solid
// shape does not see that shape.
void render_scene(const world::Scene& scene, const Pose& camera_pose_world, const CameraParams& camera,
                  cv::Mat& gray_out);

class Renderer {
 public:
  // Keeps a reference to `world`, whose scene it reads at every render.
  Renderer(const world::World& world, CameraParams camera);

  // From the camera mounted on a vehicle at `vehicle_pose` (body -> world).
  cv::Mat render(const Pose& vehicle_pose) const;
  cv::Mat render(const world::TrueState& state) const;
  // From an explicit camera pose (camera frame: x optical axis, y left, z up).
  cv::Mat render_from_camera(const Pose& camera_pose_world) const;
  void render_into(const Pose& vehicle_pose, cv::Mat& gray_out) const;

  const CameraParams& camera() const { return camera_; }

 private:
  const world::World* world_;
  CameraParams camera_;
};

}  // namespace rig::render
