#include "emulators/camera/stimulus_injector.hpp"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace emulators::camera {
namespace {

namespace fs = std::filesystem;

// A QQVGA-configured sensor, as the detector firmware leaves it.
void configure_qqvga(Ov7670& cam) {
  const uint8_t regs[][2] = {{0x0C, 0x04}, {0x3E, 0x1A}, {0x72, 0x22}, {0x73, 0xF2}, {0x3A, 0x04}};
  for (const auto& r : regs) ASSERT_EQ(cam.transfer(0, r, 2, nullptr, 0), bus::Reply::ack);
}

cv::Mat numbered(int k, int w = 99, int h = 72) {
  cv::Mat m(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>((x + 3 * y + 17 * k) & 0xFF);
  return m;
}

TEST(StimulusInjector, ReplicateOpticsDeliversTheSceneOnTheSensorGrid) {
  Ov7670 cam;
  configure_qqvga(cam);
  PushedFrameSource src("test");
  src.push(numbered(0));
  InjectorOptions opt;
  opt.optics = Optics::replicate;
  StimulusInjector inj(src, cam, opt);
  inj.start(1000);
  EXPECT_EQ(inj.next_due_us(), 1000u + 33320u);
  std::vector<uint8_t> bytes;
  SensorMode mode;
  ASSERT_EQ(inj.render(bytes, mode), InjectOutcome::frame);
  ASSERT_EQ(bytes.size(), 160u * 120u * 2u);
  const cv::Mat scene = numbered(0);
  for (int cy = 0; cy < 120; ++cy)
    for (int cx = 0; cx < 160; ++cx)
      ASSERT_EQ(bytes[size_t(cy) * 320 + size_t(cx) * 2], scene.at<uint8_t>(cy * 72 / 120, cx * 99 / 160))
          << cx << "," << cy;
  EXPECT_EQ(inj.next_due_us(), 1000u + 2 * 33320u);
  EXPECT_EQ(inj.render(bytes, mode), InjectOutcome::end_of_stimulus);
}

TEST(StimulusInjector, LoopsAnImageSequenceAndAppliesShiftAndGain) {
  const fs::path dir = fs::path(testing::TempDir()) / "injector_seq";
  fs::create_directories(dir);
  for (int k = 0; k < 3; ++k)
    ASSERT_TRUE(cv::imwrite((dir / ("f_" + std::to_string(k) + ".png")).string(),
                            cv::Mat(120, 160, CV_8UC1, cv::Scalar(40 + 10 * k))));
  VideoFileSource src((dir / "f_%d.png").string());
  Ov7670 cam;
  configure_qqvga(cam);
  InjectorOptions opt;
  opt.loops = 2;
  opt.gain = 2.0;
  StimulusInjector inj(src, cam, opt);
  inj.start(0);
  std::vector<uint8_t> bytes;
  SensorMode mode;
  std::vector<int> seen;
  while (inj.render(bytes, mode) == InjectOutcome::frame) seen.push_back(bytes[0]);
  EXPECT_EQ(seen, (std::vector<int>{80, 100, 120, 80, 100, 120}));
  EXPECT_EQ(inj.loops_started(), 2u);
}

TEST(StimulusInjector, ShiftMovesContentAndReplicatesTheEdge) {
  Ov7670 cam;
  configure_qqvga(cam);
  cv::Mat scene(120, 160, CV_8UC1, cv::Scalar(0));
  scene.col(0).setTo(200);
  PushedFrameSource src("test");
  src.push(scene);
  InjectorOptions opt;
  opt.shift_x_px = 5;
  StimulusInjector inj(src, cam, opt);
  inj.start(0);
  std::vector<uint8_t> bytes;
  SensorMode mode;
  ASSERT_EQ(inj.render(bytes, mode), InjectOutcome::frame);
  for (int x = 0; x <= 5; ++x) EXPECT_EQ(bytes[size_t(x) * 2], 200) << x;
  EXPECT_EQ(bytes[6 * 2], 0);
}

TEST(StimulusInjector, StoppedSensorDeliversNothingButTimeGoesOn) {
  Ov7670 cam;
  configure_qqvga(cam);
  cam.stop_streaming_after(1);
  PushedFrameSource src("test");
  src.push(numbered(0, 160, 120));
  src.push(numbered(1, 160, 120));
  StimulusInjector inj(src, cam, InjectorOptions{});
  inj.start(0);
  std::vector<uint8_t> bytes;
  SensorMode mode;
  EXPECT_EQ(inj.render(bytes, mode), InjectOutcome::frame);
  EXPECT_EQ(inj.render(bytes, mode), InjectOutcome::sensor_not_streaming);
  EXPECT_EQ(inj.next_due_us(), 3u * 33320u);
  EXPECT_EQ(src.pending(), 1u);
}

TEST(StimulusInjector, UnsupportedModeSaysWhy) {
  Ov7670 cam;
  const uint8_t bayer[2] = {0x12, 0x01};
  cam.transfer(0, bayer, 2, nullptr, 0);
  PushedFrameSource src("test");
  src.push(numbered(0));
  StimulusInjector inj(src, cam, InjectorOptions{});
  inj.start(0);
  std::vector<uint8_t> bytes;
  SensorMode mode;
  EXPECT_EQ(inj.render(bytes, mode), InjectOutcome::mode_unsupported);
  EXPECT_NE(inj.last_reason().find("Bayer"), std::string::npos);
}

TEST(StimulusInjector, CropOutsideTheFrameNamesTheRectangle) {
  Ov7670 cam;
  configure_qqvga(cam);
  PushedFrameSource src("render");
  src.push(numbered(0));
  InjectorOptions opt;
  opt.crop = cv::Rect(50, 0, 60, 10);
  StimulusInjector inj(src, cam, opt);
  inj.start(0);
  std::vector<uint8_t> bytes;
  SensorMode mode;
  try {
    inj.render(bytes, mode);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("60x10+50+0"), std::string::npos) << e.what();
  }
}

TEST(VideoFileSource, MissingFileIsAClearError) {
  try {
    VideoFileSource src("/nonexistent/clip.avi");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/clip.avi"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
  }
}

TEST(VideoFileSource, UnreadableFileIsAClearError) {
  const fs::path bad = fs::path(testing::TempDir()) / "not_a_video.avi";
  {
    std::FILE* f = std::fopen(bad.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("garbage, not a video", f);
    std::fclose(f);
  }
  EXPECT_THROW(VideoFileSource src(bad.string()), std::runtime_error);
}

}  // namespace
}  // namespace emulators::camera
