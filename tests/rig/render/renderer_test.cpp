// What the renderer draws, where, and that it draws it the same every time.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "rig/render/renderer.hpp"
#include "typical_scene.hpp"

namespace rig::render {
namespace {
using world::ObstacleSpec;
using world::World;
using world::WorldSpec;

WorldSpec room() {
  WorldSpec s;
  s.start.position_m = {-3.0, 0.0, 1.0};
  return s;
}

WorldSpec room_with_box(const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  WorldSpec s = room();
  ObstacleSpec o;
  o.name = "box";
  o.center_m = center;
  o.size_m = size;
  o.texture = {world::TexturePattern::plain, 1.0, 1.0, 1.0, 1};
  s.obstacles.push_back(o);
  return s;
}

const Pose kCamera{{-3.0, 0.0, 1.0}, Eigen::Quaterniond::Identity()};  // looking along +x

cv::Mat render_at(const WorldSpec& s, const Pose& camera_pose, CameraParams cam = {}) {
  World w(s);
  return Renderer(w, cam).render_from_camera(camera_pose);
}

// Pixels where the box changed the picture.
cv::Mat box_mask(const WorldSpec& with_box, const Pose& pose = kCamera, CameraParams cam = {}) {
  cv::Mat diff;
  cv::absdiff(render_at(with_box, pose, cam), render_at(room(), pose, cam), diff);
  return diff > 0;
}

struct Bounds {
  double u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
};

Bounds projected_corners(const Eigen::Vector3d& c, const Eigen::Vector3d& size, const Pose& pose,
                         const CameraParams& cam) {
  Bounds b;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d k((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    const auto p = project(pose, cam, c + k.cwiseProduct(size));
    EXPECT_TRUE(p);
    b.u_lo = std::min(b.u_lo, p->x()), b.u_hi = std::max(b.u_hi, p->x());
    b.v_lo = std::min(b.v_lo, p->y()), b.v_hi = std::max(b.v_hi, p->y());
  }
  return b;
}

Bounds mask_bounds(const cv::Mat& mask) {
  Bounds b;
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c)
      if (mask.at<uint8_t>(r, c)) {
        b.u_lo = std::min<double>(b.u_lo, c), b.u_hi = std::max<double>(b.u_hi, c + 1);
        b.v_lo = std::min<double>(b.v_lo, r), b.v_hi = std::max<double>(b.v_hi, r + 1);
      }
  return b;
}

double mask_centroid_u(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return m.m10 / m.m00 + 0.5;
}

TEST(Renderer, ImageHasTheCameraSizeAndSomethingToSee) {
  const cv::Mat img = render_at(testing::typical_arena(), kCamera);
  EXPECT_EQ(img.type(), CV_8UC1);
  EXPECT_EQ(img.cols, 99);
  EXPECT_EQ(img.rows, 72);
  double lo = 0, hi = 0;
  cv::minMaxLoc(img, &lo, &hi);
  EXPECT_GT(hi - lo, 100.0);  // textures and shading give edges
}

TEST(Renderer, BoxAppearsAtItsProjectedPosition) {
  const CameraParams cam;
  const Eigen::Vector3d c(-1.0, 0.3, 1.2), size(0.3, 0.3, 0.3);
  const Bounds want = projected_corners(c, size, kCamera, cam);
  const Bounds got = mask_bounds(box_mask(room_with_box(c, size)));
  // The silhouette's bounding rectangle is that of its projected corners, to a pixel.
  EXPECT_NEAR(got.u_lo, want.u_lo, 1.0);
  EXPECT_NEAR(got.u_hi, want.u_hi, 1.0);
  EXPECT_NEAR(got.v_lo, want.v_lo, 1.0);
  EXPECT_NEAR(got.v_hi, want.v_hi, 1.0);
}

TEST(Renderer, CentredBoxIsCentred) {
  const cv::Mat mask = box_mask(room_with_box({-1.0, 0.0, 1.0}, {0.3, 0.3, 0.3}));
  const cv::Moments m = cv::moments(mask, true);
  EXPECT_NEAR(m.m10 / m.m00 + 0.5, 49.5, 0.5);
  EXPECT_NEAR(m.m01 / m.m00 + 0.5, 36.0, 0.5);
}

TEST(Renderer, CloserBoxCoversMorePixels) {
  const Eigen::Vector3d size(0.3, 0.3, 0.3);
  const int far = cv::countNonZero(box_mask(room_with_box({0.0, 0.0, 1.0}, size)));
  const int near = cv::countNonZero(box_mask(room_with_box({-2.0, 0.0, 1.0}, size)));
  EXPECT_GT(far, 10);
  // Three times closer: about nine times the area.
  EXPECT_GT(near, 6 * far);
  EXPECT_LT(near, 12 * far);
}

TEST(Renderer, BoxOnTheLeftIsInTheLeftHalf) {
  const cv::Mat left = box_mask(room_with_box({-1.5, 0.5, 1.0}, {0.2, 0.2, 0.2}));
  ASSERT_GT(cv::countNonZero(left), 0);
  EXPECT_LT(mask_bounds(left).u_hi, 49.5);
  const cv::Mat right = box_mask(room_with_box({-1.5, -0.5, 1.0}, {0.2, 0.2, 0.2}));
  EXPECT_GT(mask_bounds(right).u_lo, 49.5);
}

TEST(Renderer, VehiclePoseUsesTheMount) {
  // The vehicle yawed 90 deg left looks along +y: a box at +y is straight ahead.
  WorldSpec s = room_with_box({-3.0, 1.5, 1.0}, {0.3, 0.3, 0.3});
  World w(s);
  CameraParams cam;
  const Renderer r(w, cam);
  const Pose vehicle{{-3.0, 0.0, 1.0}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))};
  World empty(room());
  cv::Mat diff;
  cv::absdiff(r.render(vehicle), Renderer(empty, cam).render(vehicle), diff);
  const cv::Mat mask = diff > 0;
  ASSERT_GT(cv::countNonZero(mask), 10);
  EXPECT_NEAR(mask_centroid_u(mask), 49.5, 0.5);
}

TEST(Renderer, SameSceneAndPoseGiveIdenticalBytes) {
  const cv::Mat a = render_at(testing::typical_arena(), kCamera);
  const cv::Mat b = render_at(testing::typical_arena(), kCamera);
  ASSERT_TRUE(a.isContinuous() && b.isContinuous());
  EXPECT_EQ(std::memcmp(a.data, b.data, a.total()), 0);
}

TEST(Renderer, IntruderIsDrawnWhereTheWorldHasMovedIt) {
  WorldSpec s = room();
  world::IntruderSpec in;
  in.name = "mover";
  in.size_m = {0.3, 0.3, 0.3};
  in.texture = {world::TexturePattern::plain, 1.0, 1.0, 1.0, 1};
  in.path = world::PathSpec::constant_velocity({-1.5, 0.8, 1.0}, {0.0, -1.0, 0.0}, 0.0, 2.0);
  s.intruders.push_back(in);
  World w(s);
  const Renderer r(w, CameraParams{});
  cv::Mat previous;
  for (int k = 0; k < 3; ++k) {
    // At t = 0, 0.4, 0.8 s the intruder is at y = 0.8, 0.4, 0: the same
    // picture as a static box standing there.
    const double y = 0.8 - 0.4 * k;
    const cv::Mat moving = r.render_from_camera(kCamera);
    const cv::Mat still = render_at(room_with_box({-1.5, y, 1.0}, {0.3, 0.3, 0.3}), kCamera);
    EXPECT_EQ(cv::norm(moving, still, cv::NORM_INF), 0.0) << "t = " << w.time_s();
    if (k > 0) {
      EXPECT_GT(cv::norm(moving, previous, cv::NORM_L1), 1000.0);
    }
    previous = moving;
    for (int i = 0; i < 400; ++i) w.step();
  }
}

// A white box coming at 2 m/s from 4 m to 2 m in a plain dark room, across
// the optical axis so that all its edges move outwards (an edge on one side
// of the axis moves towards it as the box nears, and may lose a sample), one
// frame every 1/30 s. Ambient light only, so that every face has the same
// grey and the image change measures covered area alone. Fails if the
// change ever shrinks; returns the largest growth from one frame to the
// next as a fraction of the whole growth (1/29 would be perfectly even).
double largest_step(int supersampling) {
  CameraParams cam;
  cam.supersampling = supersampling;
  cam.ambient = 1.0;
  const world::TextureSpec dark{world::TexturePattern::plain, 1.0, 0.2, 0.2, 1};
  WorldSpec plain_room = room();
  plain_room.arena.wall_texture = plain_room.arena.floor_texture = plain_room.arena.ceiling_texture = dark;
  const cv::Mat background = render_at(plain_room, kCamera, cam);
  std::vector<double> change;
  for (int f = 0; f < 30; ++f) {
    WorldSpec s = room_with_box({1.0 - f * (2.0 / 30.0), 0.05, 1.05}, {0.2, 0.2, 0.2});
    s.arena = plain_room.arena;
    cv::Mat diff;
    cv::absdiff(render_at(s, kCamera, cam), background, diff);
    change.push_back(cv::sum(diff)[0]);
  }
  double largest = 0.0;
  for (size_t f = 1; f < change.size(); ++f) {
    EXPECT_GE(change[f], change[f - 1]) << "frame " << f << " at supersampling " << supersampling;
    largest = std::max(largest, change[f] - change[f - 1]);
  }
  return largest / (change.back() - change.front());
}

TEST(Renderer, ApproachingBoxGrowsSmoothly) {
  // Point sampling moves an edge only when it crosses a sample: whole-pixel
  // steps without supersampling, 1/4 px with the default 2 x 2 (N-rooks), 1/9 with 3 x 3.
  const double plain = largest_step(1);
  const double supersampled = largest_step(CameraParams{}.supersampling);
  const double fine = largest_step(3);
  std::printf("largest step: %.3f (1x1) %.3f (default) %.3f (3x3)\n", plain, supersampled, fine);
  EXPECT_LT(supersampled, 0.75 * plain);
  EXPECT_LT(fine, supersampled);
}

TEST(Renderer, BadCameraIsRefusedByName) {
  World w(room());
  CameraParams cam;
  cam.supersampling = 0;
  try {
    Renderer r(w, cam);
    FAIL() << "accepted supersampling 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("camera.supersampling"), std::string::npos);
  }
}

}  // namespace
}  // namespace rig::render
