// The trajectory figure draws the scene where it is: an obstacle's pixels
// carry the obstacle colour, the flown path its own, and an unwritable path
// is an error rather than a silent success.
#include "rig/trial/plots.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace {

rig::scenario::Scenario scene() {
  rig::scenario::Scenario s;
  s.name = "plot-test";
  s.arena.size_m = {10, 6, 3};
  rig::scenario::ObstacleSpec box;
  box.name = "box";
  box.center_m = {2.0, 1.0, 1.0};
  box.size_m = {1.0, 1.0, 2.0};
  s.obstacles.push_back(box);
  return s;
}

TEST(TrajectoryPlot, DrawsObstacleAndPathWhereTheyAre) {
  rig::trial::Timeline t;
  for (int i = 0; i <= 100; ++i) {
    rig::trial::TimelineRow r;
    r.t_s = i * 0.1;
    r.pos_m = {-4.0 + 0.05 * i, -1.0, 1.0};
    t.push_back(r);
  }
  const std::string path =
      (std::filesystem::temp_directory_path() / "trajectory_plot_test.png").string();
  std::string error;
  ASSERT_TRUE(rig::trial::write_trajectory_png(scene(), t, {}, path, error)) << error;
  const cv::Mat img = cv::imread(path);
  ASSERT_FALSE(img.empty());
  // Top view: 1000 px wide, 40 px margins, 92 px per metre; x=-5 at column 40,
  // y=+3 at row 40. The box centre (2, 1) is at column 40+7*92=684, row 40+2*92=224.
  const cv::Vec3b box = img.at<cv::Vec3b>(224, 684);
  EXPECT_EQ(box, cv::Vec3b(90, 90, 200));
  // The path at x=-2 (column 40+3*92=316), y=-1 (row 40+4*92=408).
  const cv::Vec3b line = img.at<cv::Vec3b>(408, 316);
  EXPECT_LT(line[2], 200) << "path pixel should not be white";
  EXPECT_GT(line[0], line[2]) << "path is drawn in blue-ish BGR";
  // A free spot stays white.
  EXPECT_EQ(img.at<cv::Vec3b>(100, 200), cv::Vec3b(255, 255, 255));
  std::filesystem::remove(path);
}

TEST(TrajectoryPlot, UnwritablePathIsAnError) {
  std::string error;
  EXPECT_FALSE(rig::trial::write_trajectory_png(scene(), {}, {}, "/nonexistent/dir/x.png", error));
  EXPECT_NE(error.find("/nonexistent/dir/x.png"), std::string::npos) << error;
}

}  // namespace
