#include "emulators/camera/ov7670.hpp"

#include <gtest/gtest.h>

#include "emulators/bus/i2c_bus.hpp"

namespace emulators::camera {
namespace {

using bus::Reply;
using ov7670::Reg;
using ov7670::reg;

Reply write(Ov7670& cam, bus::TimeUs t, Reg r, uint8_t v) {
  const uint8_t tx[2] = {reg(r), v};
  return cam.transfer(t, tx, 2, nullptr, 0);
}

uint8_t read(Ov7670& cam, bus::TimeUs t, Reg r) {
  const uint8_t tx = reg(r);
  uint8_t value = 0xEE;
  EXPECT_EQ(cam.transfer(t, &tx, 1, &value, 1), Reply::ack);
  return value;
}

TEST(Ov7670, AnswersItsIdsAtAddress0x21) {
  Ov7670 cam;
  bus::I2cBus bus;
  ASSERT_TRUE(bus.attach(cam));
  const uint8_t pid = reg(Reg::pid);
  uint8_t v = 0;
  EXPECT_EQ(bus.transfer(0, 0x21, &pid, 1, &v, 1), Reply::ack);
  EXPECT_EQ(v, 0x76);
  EXPECT_EQ(read(cam, 0, Reg::ver), 0x73);
  EXPECT_EQ(read(cam, 0, Reg::midh), 0x7F);
  EXPECT_EQ(read(cam, 0, Reg::midl), 0xA2);
  EXPECT_EQ(bus.transfer(0, 0x42, &pid, 1, &v, 1), Reply::nack_address);  // 8-bit id is wrong
}

TEST(Ov7670, ResetDefaultsStreamVgaUyvyAt30Fps) {
  Ov7670 cam;
  const SensorMode m = cam.mode();
  ASSERT_TRUE(m.supported) << m.why_unsupported;
  EXPECT_EQ(m.width, 640);
  EXPECT_EQ(m.height, 480);
  EXPECT_EQ(m.format, SensorFormat::yuv422);
  EXPECT_EQ(m.yuv_order, YuvOrder::uyvy);  // TSLB default 0x0D has bit3 set
  EXPECT_EQ(m.frame_period_us, 33320u);    // 2*784*510 / 24 MHz
}

TEST(Ov7670, Com7ResetRestoresDefaultsAndNeedsOneMillisecond) {
  Ov7670 cam;
  ASSERT_EQ(write(cam, 10, Reg::clkrc, 0x05), Reply::ack);
  ASSERT_EQ(write(cam, 20, Reg::com7, 0x80), Reply::ack);
  const uint8_t tx = reg(Reg::clkrc);
  uint8_t v = 0;
  EXPECT_EQ(cam.transfer(500, &tx, 1, &v, 1), Reply::nack_address);
  EXPECT_EQ(read(cam, 20 + Ov7670::kResetSettleUs, Reg::clkrc), 0x80);
  EXPECT_EQ(read(cam, 2000, Reg::com7), 0x00);  // bit7 self-clears
  EXPECT_EQ(cam.stats().resets, 1u);
  EXPECT_EQ(cam.stats().refused, 1u);
}

TEST(Ov7670, ReadOnlyIdsIgnoreWrites) {
  Ov7670 cam;
  EXPECT_EQ(write(cam, 0, Reg::pid, 0x12), Reply::ack);
  EXPECT_EQ(read(cam, 0, Reg::pid), 0x76);
}

TEST(Ov7670, MultiByteTransfersAreNotSccb) {
  Ov7670 cam;
  const uint8_t tx[3] = {reg(Reg::clkrc), 1, 2};
  uint8_t rx[2];
  EXPECT_EQ(cam.transfer(0, tx, 3, nullptr, 0), Reply::nack_data);
  EXPECT_EQ(cam.transfer(0, tx, 1, rx, 2), Reply::nack_data);
  EXPECT_EQ(read(cam, 0, Reg::clkrc), 0x80);
}

TEST(Ov7670, PointerWriteThenReadAsTwoPhaseSccb) {
  Ov7670 cam;
  const uint8_t ptr = reg(Reg::ver);
  uint8_t v = 0;
  EXPECT_EQ(cam.transfer(0, &ptr, 1, nullptr, 0), Reply::ack);
  EXPECT_EQ(cam.transfer(0, nullptr, 0, &v, 1), Reply::ack);
  EXPECT_EQ(v, 0x73);
}

// Implementation Guide v1.0, QQVGA YUV: COM3 0x04, COM14 0x1A, DCWCTR 0x22, PCLK_DIV 0xF2.
TEST(Ov7670, QqvgaYuyvFromTheImplementationGuide) {
  Ov7670 cam;
  write(cam, 0, Reg::com7, 0x00);
  write(cam, 0, Reg::com3, 0x04);
  write(cam, 0, Reg::com14, 0x1A);
  write(cam, 0, Reg::scaling_dcwctr, 0x22);
  write(cam, 0, Reg::scaling_pclk_div, 0xF2);
  write(cam, 0, Reg::tslb, 0x04);
  write(cam, 0, Reg::com13, 0x88);
  const SensorMode m = cam.mode();
  ASSERT_TRUE(m.supported) << m.why_unsupported;
  EXPECT_EQ(m.width, 160);
  EXPECT_EQ(m.height, 120);
  EXPECT_EQ(m.yuv_order, YuvOrder::yuyv);
  EXPECT_EQ(cam.write_log().size(), 7u);
}

TEST(Ov7670, DownsamplingWithoutMatchingPclkDividerIsNotAStream) {
  Ov7670 cam;
  write(cam, 0, Reg::com3, 0x04);
  write(cam, 0, Reg::scaling_dcwctr, 0x22);  // PCLK left undivided
  const SensorMode m = cam.mode();
  EXPECT_FALSE(m.supported);
  EXPECT_NE(m.why_unsupported.find("PCLK"), std::string::npos);
}

TEST(Ov7670, PredefinedQcifAndRgb565) {
  Ov7670 cam;
  write(cam, 0, Reg::com7, 0x0C);   // QCIF + RGB
  EXPECT_FALSE(cam.mode().supported);  // COM15 still RGB444/normal
  write(cam, 0, Reg::com15, 0xD0);  // RGB565, full range
  const SensorMode m = cam.mode();
  ASSERT_TRUE(m.supported) << m.why_unsupported;
  EXPECT_EQ(m.width, 176);
  EXPECT_EQ(m.height, 144);
  EXPECT_EQ(m.format, SensorFormat::rgb565);
}

TEST(Ov7670, FramePeriodFollowsPrescalerAndPll) {
  Ov7670 cam;
  write(cam, 0, Reg::clkrc, 0x01);  // /2
  EXPECT_EQ(cam.mode().frame_period_us, 66640u);
  write(cam, 0, Reg::dblv, 0x4A);   // PLL x4: 24*4/2 = 48 MHz
  EXPECT_EQ(cam.mode().frame_period_us, 16660u);
  write(cam, 0, Reg::clkrc, 0x40);  // external clock directly
  EXPECT_EQ(cam.mode().frame_period_us, 33320u);
}

TEST(Ov7670, FaultKnobs) {
  Ov7670 cam;
  const uint8_t tx = reg(Reg::pid);
  uint8_t v = 0;
  cam.set_fault(Ov7670Fault::absent);
  EXPECT_EQ(cam.transfer(0, &tx, 1, &v, 1), Reply::nack_address);
  EXPECT_FALSE(cam.streaming());
  cam.set_fault(Ov7670Fault::stuck);
  EXPECT_EQ(cam.transfer(0, &tx, 1, &v, 1), Reply::stuck);
  cam.set_fault(Ov7670Fault::wrong_id);
  EXPECT_EQ(read(cam, 0, Reg::pid), 0x77);
  cam.set_fault(Ov7670Fault::none);
  cam.stop_streaming_after(2);
  EXPECT_TRUE(cam.streaming());
  cam.count_frame();
  cam.count_frame();
  EXPECT_FALSE(cam.streaming());
}

}  // namespace
}  // namespace emulators::camera
