// The pinhole model: projection, ray directions, the mount.
#include <gtest/gtest.h>

#include <cmath>

#include "rig/render/camera.hpp"

namespace rig::render {
namespace {

TEST(Camera, AxisHitsTheImageCentreAndLeftIsLeft) {
  const CameraParams cam;
  const Pose p;  // at the origin looking along +x
  const auto centre = project(p, cam, {2.0, 0.0, 0.0});
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 49.5, 1e-12);
  EXPECT_NEAR(centre->y(), 36.0, 1e-12);
  const auto left = project(p, cam, {2.0, 0.5, 0.3});
  ASSERT_TRUE(left);
  EXPECT_LT(left->x(), 49.5);  // +y (left) appears left of centre
  EXPECT_LT(left->y(), 36.0);  // +z (up) appears above centre
  EXPECT_FALSE(project(p, cam, {-1.0, 0.0, 0.0}));
}

TEST(Camera, FieldOfViewSpansTheImageWidth) {
  CameraParams cam;
  cam.horizontal_fov_rad = 1.0;
  const Pose p;
  const double half = 0.5;
  const auto edge = project(p, cam, {1.0, std::tan(half), 0.0});
  ASSERT_TRUE(edge);
  EXPECT_NEAR(edge->x(), 0.0, 1e-9);
  // And ray_direction_camera inverts project.
  const Eigen::Vector3d d = ray_direction_camera(cam, 10.25, 60.5);
  const auto back = project(p, cam, d * 3.0);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->x(), 10.25, 1e-9);
  EXPECT_NEAR(back->y(), 60.5, 1e-9);
}

TEST(Camera, MountOffsetAndPitchFollowTheVehicle) {
  CameraParams cam;
  cam.mount_position_body_m = {0.1, 0.0, 0.02};
  cam.mount_pitch_rad = 0.2;
  Pose v;
  v.position_m = {1, 2, 1};
  v.orientation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());  // facing +y
  const Pose c = camera_pose(v, cam);
  EXPECT_NEAR((c.position_m - Eigen::Vector3d(1.0, 2.1, 1.02)).norm(), 0.0, 1e-12);
  const Eigen::Vector3d axis = c.orientation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(axis.y(), std::cos(0.2), 1e-12);
  EXPECT_NEAR(axis.z(), std::sin(0.2), 1e-12);  // pitched up
}

}  // namespace
}  // namespace rig::render
