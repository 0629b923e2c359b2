#include "emulators/px4flow/px4flow_emulator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstring>

namespace {

using emulators::px4flow::FlowState;
using emulators::px4flow::Px4FlowEmulator;

std::array<uint8_t, 25> read_integral(Px4FlowEmulator& e, uint64_t t) {
  std::array<uint8_t, 25> out{};
  const uint8_t reg = 0x16;
  EXPECT_EQ(e.transfer(t, &reg, 1, out.data(), out.size()), emulators::bus::Reply::ack);
  return out;
}
int16_t s16(const uint8_t* p) { return static_cast<int16_t>(p[0] | (p[1] << 8)); }
uint32_t u32(const uint8_t* p) { return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<uint32_t>(p[3]) << 24); }

TEST(Px4FlowEmulator, IntegratesThePiecewiseConstantStateBetweenReadouts) {
  Px4FlowEmulator e(1);
  e.params().flow_noise_sd_radps = 0.0;
  e.params().gyro_noise_sd_radps = 0.0;
  FlowState s;
  s.height_m = 2.0;
  s.body_velocity_mps = {1.0, 0.0, 0.0};
  e.set_state(0, s);
  read_integral(e, 0);
  s.body_velocity_mps = {0.0, 0.0, 0.0};
  e.set_state(20000, s);  // 20 ms at 1 m/s, then 30 ms still
  const auto f = read_integral(e, 50000);
  EXPECT_EQ(u32(f.data() + 12), 50000u);  // integration_timespan
  EXPECT_EQ(f[0] | (f[1] << 8), 20);       // 400 Hz frames
  EXPECT_EQ(s16(f.data() + 4), -100);       // flow_y = -v_x/d * t = -0.5 rad/s * 0.02 s = -0.01 rad
  EXPECT_EQ(s16(f.data() + 20), 2000);      // ground distance mm
  EXPECT_EQ(f[24], 255);
}

TEST(Px4FlowEmulator, TiltLengthensTheOpticalAxis) {
  Px4FlowEmulator e(1);
  e.params().flow_noise_sd_radps = 0.0;
  FlowState s;
  s.height_m = 1.0;
  s.tilt_cos = 0.5;
  e.set_state(0, s);
  const auto f = read_integral(e, 10000);
  EXPECT_EQ(s16(f.data() + 20), 2000);
}

TEST(Px4FlowEmulator, NoTextureNoFlowButTheGyroStillCounts) {
  Px4FlowEmulator e(1);
  e.params().gyro_noise_sd_radps = 0.0;
  FlowState s;
  s.height_m = 1.0;
  s.texture_quality = 0.0;
  s.body_rate_radps = {1.0, 0.0, 0.0};
  e.set_state(0, s);
  const auto f = read_integral(e, 10000);
  EXPECT_EQ(f[24], 0);
  EXPECT_EQ(s16(f.data() + 2), 0);
  EXPECT_EQ(s16(f.data() + 6), 100);  // 1 rad/s * 10 ms
}

TEST(Px4FlowEmulator, FrameCounterAdvancesUnlessFrozen) {
  Px4FlowEmulator e(1);
  FlowState s;
  s.height_m = 1.0;
  e.set_state(0, s);
  std::array<uint8_t, 47> a{}, b{};
  const uint8_t reg = 0x00;
  e.transfer(10000, &reg, 1, a.data(), a.size());
  e.transfer(20000, &reg, 1, b.data(), b.size());
  EXPECT_NE(a[0] | (a[1] << 8), b[0] | (b[1] << 8));
  e.faults().frozen_data = true;
  e.transfer(30000, &reg, 1, a.data(), a.size());
  e.transfer(40000, &reg, 1, b.data(), b.size());
  EXPECT_EQ(a, b);
}

TEST(Px4FlowEmulator, SameSeedSameBytes) {
  auto run = [](uint64_t seed) {
    Px4FlowEmulator e(seed);
    FlowState s;
    s.height_m = 1.0;
    std::vector<uint8_t> all;
    for (int i = 1; i <= 20; ++i) {
      s.body_rate_radps.x = 0.1 * i;
      e.set_state(static_cast<uint64_t>(i) * 5000, s);
      const auto f = read_integral(e, static_cast<uint64_t>(i) * 10000);
      all.insert(all.end(), f.begin(), f.end());
    }
    return all;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

}  // namespace
