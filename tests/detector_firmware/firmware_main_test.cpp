// firmware_main (the entry point both ports call) on the in-process board.
#include <gtest/gtest.h>

#include "detector_bench.hpp"
#include "hal/board.hpp"

namespace detector_test {
namespace {

TEST(FirmwareMain, RunsTheCompiledInDetectorAndReturnsWhenTheBoardStops) {
  emulators::camera::PushedFrameSource src("grey");
  for (int k = 0; k < 10; ++k) src.push(cv::Mat(480, 640, CV_8UC3, cv::Scalar(10 * k, 50, 90)));
  DetectorBench bench(src, {});  // area optics: a VGA colour scene onto QQVGA
  EXPECT_EQ(firmware_main(bench), 0);
  const Decoded out = decode_line(bench.uart().line());
  EXPECT_EQ(out.results.size(), 10u);
  EXPECT_EQ(bench.sensor().stats().resets, 1u);
}

}  // namespace
}  // namespace detector_test
