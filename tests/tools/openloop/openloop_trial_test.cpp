// Whole trials through the real detector firmware process (rig/process, the
// host port, lockstep): the SCCB set-up is the datasheet's; a camera that
// never answers or stops is reported on the link; the link budget over a
// minute of simulated time; bad input.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include "trial_support.hpp"

namespace {

namespace fs = std::filesystem;
namespace st = protocols::detector_status;
constexpr uint64_t kFramePeriodUs = 33'320;  // the OV7670 at 24 MHz, prescaler 1

// A dark square growing on a light checker background, as a PNG sequence
// (lossless): `frames` frames of 160x120.
std::string make_stimulus(const std::string& name, int frames) {
  const fs::path dir = fs::path(testing::TempDir()) / "openloop_trial" / name;
  fs::create_directories(dir);
  for (int k = 0; k < frames; ++k) {
    cv::Mat m(120, 160, CV_8UC1);
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>(170 + ((x / 8 + y / 8) % 2) * 30);
    const int half = 3 + (k % 60) * (k % 60) / 60;
    cv::rectangle(m, cv::Rect(60 - half, 60 - half, 2 * half, 2 * half), cv::Scalar(30), cv::FILLED);
    char file[32];
    std::snprintf(file, sizeof file, "f_%04d.png", k);
    EXPECT_TRUE(cv::imwrite((dir / file).string(), m));
  }
  return (dir / "f_%04d.png").string();
}

TEST(OpenloopTrial, SccbConfigurationIsTheDatasheetsForQqvgaYuv) {
  const std::string video = make_stimulus("sccb", 10);
  tools::openloop::OpenloopSummary s;
  std::ostringstream out, err;
  ASSERT_EQ(tools::openloop::run_openloop(
                openloop_test::trial_options(video, testing::TempDir() + "/sccb.csv"), out, err, &s),
            0)
      << err.str();
  // The OV7670 Implementation Guide's QQVGA YUV lines, on the emulator's register file.
  const auto& r = s.sensor_registers;
  EXPECT_EQ(r[0x12], 0x00);  // COM7 YUV
  EXPECT_EQ(r[0x0C], 0x04);  // COM3 DCW enable
  EXPECT_EQ(r[0x3E], 0x1A);  // COM14
  EXPECT_EQ(r[0x70], 0x3A);  // SCALING_XSC
  EXPECT_EQ(r[0x71], 0x35);  // SCALING_YSC
  EXPECT_EQ(r[0x72], 0x22);  // SCALING_DCWCTR
  EXPECT_EQ(r[0x73], 0xF2);  // SCALING_PCLK_DIV
  EXPECT_EQ(r[0xA2], 0x02);  // SCALING_PCLK_DELAY
  EXPECT_EQ(r[0x11] & 0x3F, 0x00);  // CLKRC prescaler 1: 30 fps from 24 MHz
  ASSERT_FALSE(s.sccb_writes.empty());
  EXPECT_EQ(s.sccb_writes.front()[0], 0x12);  // reset through COM7 first
  EXPECT_EQ(s.sccb_writes.front()[1], 0x80);
  EXPECT_EQ(s.sensor_width, 160);
  EXPECT_EQ(s.sensor_height, 120);
  EXPECT_TRUE(s.sensor_yuyv);
  EXPECT_EQ(s.sensor_frame_period_us, kFramePeriodUs);
  // Frames at the sensor's rate in simulated time.
  ASSERT_GE(s.frame_vsync_us.size(), 2u);
  EXPECT_EQ(s.frame_vsync_us[1] - s.frame_vsync_us[0], kFramePeriodUs);
}

TEST(OpenloopTrial, CameraThatNeverAnswersIsReportedOnTheLink) {
  const std::string video = make_stimulus("nocam", 10);
  auto o = openloop_test::trial_options(video, testing::TempDir() + "/nocam.csv");
  o.no_camera = true;
  tools::openloop::OpenloopSummary s;
  std::ostringstream out, err;
  ASSERT_EQ(tools::openloop::run_openloop(o, out, err, &s), 0) << err.str();
  EXPECT_EQ(s.frames_sent, 0u);
  EXPECT_TRUE(s.decoded.empty());
  ASSERT_GE(s.heartbeats.size(), 2u) << "the firmware went quiet instead of reporting";
  for (const auto& hb : s.heartbeats) EXPECT_NE(hb.status & st::camera_not_configured, 0);
  EXPECT_LE(s.heartbeat_done_us.front(), 1'010'000u);
}

TEST(OpenloopTrial, CameraThatStopsSendingFramesIsReportedOnTheLink) {
  const std::string video = make_stimulus("stop", 40);
  auto o = openloop_test::trial_options(video, testing::TempDir() + "/stop.csv");
  o.stop_after_frames = 12;
  tools::openloop::OpenloopSummary s;
  std::ostringstream out, err;
  ASSERT_EQ(tools::openloop::run_openloop(o, out, err, &s), 0) << err.str();
  ASSERT_EQ(s.frames_sent, 12u);
  EXPECT_EQ(s.results, 12u);
  const uint64_t last_vsync = s.frame_vsync_us.back();
  size_t i = 0;
  while (i < s.heartbeats.size() && s.heartbeat_done_us[i] <= last_vsync) ++i;
  ASSERT_LT(i, s.heartbeats.size()) << "no heartbeat after the camera stopped";
  EXPECT_NE(s.heartbeats[i].status & st::camera_stalled, 0);
  EXPECT_LE(s.heartbeat_done_us[i], last_vsync + 2 * kFramePeriodUs + 10'000);
  EXPECT_EQ(s.heartbeats[i].frames_processed, 12u);
  EXPECT_NE(s.heartbeats.back().status & st::camera_stalled, 0);
  // The CSV holds the twelve frames the firmware saw.
  std::ifstream csv(testing::TempDir() + "/stop.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 13);
}

TEST(OpenloopTrial, LinkBudgetHoldsForAMinuteAt30Fps) {
  // 91 frames played 20 times: 1820 frames, 60.6 s at the camera's rate.
  const std::string video = make_stimulus("minute", 91);
  auto o = openloop_test::trial_options(video, testing::TempDir() + "/minute.csv");
  o.loops = 20;
  tools::openloop::OpenloopSummary s;
  std::ostringstream out, err;
  ASSERT_EQ(tools::openloop::run_openloop(o, out, err, &s), 0) << err.str();
  ASSERT_EQ(s.frames_sent, 1820u);
  ASSERT_GE(s.frame_vsync_us.back() - s.frame_vsync_us.front(), 60'000'000u);
  ASSERT_EQ(s.results, s.frames_sent) << "a result was dropped";
  uint64_t worst = 0;
  for (size_t k = 0; k < s.decoded.size(); ++k) {
    ASSERT_EQ(s.decoded[k].seq, k + 1);
    const uint64_t on_line = s.result_done_us[k] - s.frame_vsync_us[k];
    ASSERT_LT(on_line, kFramePeriodUs) << "frame " << k << " late";
    ASSERT_EQ(s.decoded[k].status & (st::frame_overrun | st::link_tx_overflow), 0) << k;
    worst = std::max(worst, on_line);
  }
  for (const auto& hb : s.heartbeats) {
    EXPECT_EQ(hb.frames_dropped, 0u);
    EXPECT_EQ(hb.link_tx_dropped, 0u);
  }
  EXPECT_GE(s.heartbeats.size(), 60u);
  std::printf("link budget (process, lockstep): %u frames over %.2f s, worst VSYNC to last byte %llu us, "
              "%zu heartbeats\n",
              s.frames_sent, double(s.frame_vsync_us.back()) / 1e6,
              static_cast<unsigned long long>(worst), s.heartbeats.size());
}

TEST(OpenloopTrial, SameInputsGiveTheSameBytes) {
  const std::string video = make_stimulus("twice", 30);
  tools::openloop::OpenloopSummary a, b;
  std::ostringstream out, err;
  ASSERT_EQ(tools::openloop::run_openloop(
                openloop_test::trial_options(video, testing::TempDir() + "/twice_a.csv"), out, err, &a),
            0)
      << err.str();
  ASSERT_EQ(tools::openloop::run_openloop(
                openloop_test::trial_options(video, testing::TempDir() + "/twice_b.csv"), out, err, &b),
            0)
      << err.str();
  EXPECT_EQ(openloop_test::read_text(testing::TempDir() + "/twice_a.csv"),
            openloop_test::read_text(testing::TempDir() + "/twice_b.csv"));
  ASSERT_EQ(a.decoded.size(), b.decoded.size());
  for (size_t k = 0; k < a.decoded.size(); ++k) {
    // Timing fields too: processing time comes from the lockstep clock.
    EXPECT_EQ(a.decoded[k].capture_time_us, b.decoded[k].capture_time_us) << k;
    EXPECT_EQ(a.decoded[k].processing_time_us, b.decoded[k].processing_time_us) << k;
    EXPECT_EQ(a.decoded[k].status, b.decoded[k].status) << k;
    EXPECT_EQ(a.result_done_us[k], b.result_done_us[k]) << k;
  }
  EXPECT_EQ(a.heartbeat_done_us, b.heartbeat_done_us);
  EXPECT_EQ(a.sccb_writes, b.sccb_writes);
}

TEST(OpenloopTrial, BadInputIsAClearErrorAndLeavesNoCsv) {
  const std::string csv = testing::TempDir() + "/bad.csv";
  fs::remove(csv);
  std::ostringstream out, err;
  EXPECT_EQ(tools::openloop::run_openloop(openloop_test::trial_options("/no/such/video.avi", csv), out, err), 1);
  EXPECT_NE(err.str().find("/no/such/video.avi"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(csv));

  auto o = openloop_test::trial_options(make_stimulus("bad", 10), csv);
  o.firmware = "/no/such/lgmd-detector";
  err.str("");
  EXPECT_EQ(tools::openloop::run_openloop(o, out, err), 1);
  EXPECT_NE(err.str().find("/no/such/lgmd-detector"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(csv));

  // Other parameters are sent to the firmware (DirectionalParams.*); a file
  // out of range is refused before anything runs.
  const std::string params = testing::TempDir() + "/other.yaml";
  std::ofstream(params) << "t_s: 500\n";
  o.firmware = LGMD_DETECTOR_EXE;
  o.params_path = params;
  err.str("");
  EXPECT_EQ(tools::openloop::run_openloop(o, out, err), 1);
  EXPECT_NE(err.str().find(params + ":1: key 't_s'"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(csv));

  // A board image that is not there, or is not an image, is named.
  o.params_path.clear();
  o.firmware_kind = tools::openloop::OpenloopOptions::FirmwareKind::board;
  o.board_image = "/no/such/lgmd-detector.elf";
  err.str("");
  EXPECT_EQ(tools::openloop::run_openloop(o, out, err), 1);
  EXPECT_NE(err.str().find("/no/such/lgmd-detector.elf"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("board-size.sh"), std::string::npos) << err.str();
  o.board_image = params;  // a YAML file
  err.str("");
  EXPECT_EQ(tools::openloop::run_openloop(o, out, err), 1);
  EXPECT_NE(err.str().find(params), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(csv));
}

}  // namespace
