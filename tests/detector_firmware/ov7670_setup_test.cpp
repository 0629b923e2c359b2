// The SCCB configuration the firmware writes, checked on the emulator's
// register file against the datasheet / implementation guide values.
#include "detector/ov7670_setup.hpp"

#include <gtest/gtest.h>

#include "detector_bench.hpp"
#include "emulators/camera/frame_source.hpp"

namespace detector_test {
namespace {

using emulators::camera::Ov7670Fault;

struct Rig {
  emulators::camera::PushedFrameSource src{"none"};
  DetectorBench bench{src, {}};
};

TEST(Ov7670Setup, WritesTheQqvgaYuvTableOfTheImplementationGuide) {
  Rig rig;
  const auto r = detector::setup_ov7670(*rig.bench.i2c(2), rig.bench.clock());
  ASSERT_EQ(r.status, detector::CameraSetupStatus::ok) << detector::to_string(r.status);
  const auto& s = rig.bench.sensor();
  // OV7670 Implementation Guide v1.0, QQVGA YUV (Table "resolution settings").
  EXPECT_EQ(s.peek(0x12), 0x00);  // COM7: YUV
  EXPECT_EQ(s.peek(0x0C), 0x04);  // COM3: DCW enable
  EXPECT_EQ(s.peek(0x3E), 0x1A);  // COM14: PCLK / 4, manual scaling
  EXPECT_EQ(s.peek(0x70), 0x3A);  // SCALING_XSC
  EXPECT_EQ(s.peek(0x71), 0x35);  // SCALING_YSC
  EXPECT_EQ(s.peek(0x72), 0x22);  // SCALING_DCWCTR: / 4 both ways
  EXPECT_EQ(s.peek(0x73), 0xF2);  // SCALING_PCLK_DIV: / 4
  EXPECT_EQ(s.peek(0xA2), 0x02);  // SCALING_PCLK_DELAY
  // Datasheet: 30 fps from XCLK 24 MHz needs f_int = 24 MHz: prescaler 1, PLL bypassed.
  EXPECT_EQ(s.peek(0x11) & 0x3F, 0x00);
  EXPECT_EQ(s.peek(0x6B) & 0xC0, 0x00);
  // Y first: TSLB bit3 = 0 and COM13 bit0 = 0.
  EXPECT_EQ(s.peek(0x3A) & 0x08, 0x00);
  EXPECT_EQ(s.peek(0x3D) & 0x01, 0x00);

  const auto mode = s.mode();
  ASSERT_TRUE(mode.supported) << mode.why_unsupported;
  EXPECT_EQ(mode.width, detector::kCameraWidth);
  EXPECT_EQ(mode.height, detector::kCameraHeight);
  EXPECT_EQ(mode.yuv_order, emulators::camera::YuvOrder::yuyv);
  EXPECT_EQ(mode.frame_period_us, detector::kCameraFramePeriodUs);

  // Reset first, and nothing else until the reset has settled.
  const auto& log = s.write_log();
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.front().reg, 0x12);
  EXPECT_EQ(log.front().value, 0x80);
  ASSERT_GE(log.size(), 2u);
  EXPECT_GE(log[1].time_us - log.front().time_us, emulators::camera::Ov7670::kResetSettleUs);
  EXPECT_EQ(s.stats().resets, 1u);
  EXPECT_EQ(s.stats().refused, 0u);
}

TEST(Ov7670Setup, AbsentCameraIsReportedNotWaitedFor) {
  Rig rig;
  rig.bench.sensor().set_fault(Ov7670Fault::absent);
  const auto r = detector::setup_ov7670(*rig.bench.i2c(2), rig.bench.clock());
  EXPECT_EQ(r.status, detector::CameraSetupStatus::no_answer);
  EXPECT_LT(rig.bench.clock().now_us(), 100'000u);
}

TEST(Ov7670Setup, StuckBusTimesOutInBoundedTime) {
  Rig rig;
  rig.bench.sensor().set_fault(Ov7670Fault::stuck);
  const auto r = detector::setup_ov7670(*rig.bench.i2c(2), rig.bench.clock());
  EXPECT_EQ(r.status, detector::CameraSetupStatus::no_answer);
  EXPECT_LE(rig.bench.clock().now_us(), 10'000u);  // one 5 ms timeout, no more
}

TEST(Ov7670Setup, AnotherSensorIsNotConfigured) {
  Rig rig;
  rig.bench.sensor().set_fault(Ov7670Fault::wrong_id);
  const auto r = detector::setup_ov7670(*rig.bench.i2c(2), rig.bench.clock());
  EXPECT_EQ(r.status, detector::CameraSetupStatus::wrong_id);
  EXPECT_EQ(r.reg, 0x0A);
  EXPECT_EQ(r.value, 0x77);
  EXPECT_EQ(rig.bench.sensor().write_log().size(), 1u);  // the reset only
}

}  // namespace
}  // namespace detector_test
