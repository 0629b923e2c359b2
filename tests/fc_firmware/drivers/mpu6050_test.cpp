// MPU6050 driver against the register-level emulator, in-process.
#include "fc/drivers/mpu6050.hpp"

#include <gtest/gtest.h>

#include "emulators/bus/i2c_bus.hpp"
#include "emulators/mpu6050/mpu6050_emulator.hpp"
#include "test_support/i2c_over_bus.hpp"

namespace {

using emulators::mpu6050::Mpu6050Emulator;
using fc::drivers::DeviceState;
using fc::drivers::ImuSample;
using fc::drivers::Mpu6050;

struct Rig {
  test_support::SimClock clock;
  emulators::bus::I2cBus bus;
  Mpu6050Emulator imu{42};
  test_support::I2cOverBus i2c{bus, clock};
  Mpu6050 driver{i2c, 0x68};
  Rig() { bus.attach(imu); }
  // read at the firmware's 500 Hz
  bool read(ImuSample& s) { clock.advance_us(2000); return driver.read(s); }
};

TEST(Mpu6050Driver, ConfiguresRegistersAsTheDatasheetAsks) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  using emulators::mpu6050::Reg;
  EXPECT_EQ(rig.imu.register_value(Reg::pwr_mgmt_1), 0x01);    // awake, PLL on gyro X
  EXPECT_EQ(rig.imu.register_value(Reg::config), 0x03);        // DLPF 44/42 Hz
  EXPECT_EQ(rig.imu.register_value(Reg::smplrt_div), 0x00);
  EXPECT_EQ(rig.imu.register_value(Reg::gyro_config), 0x18);   // +-2000 dps
  EXPECT_EQ(rig.imu.register_value(Reg::accel_config), 0x10);  // +-8 g
  EXPECT_EQ(rig.imu.sample_rate_hz(), 1000u);
  // The reset wait came from the clock, not from a spin.
  EXPECT_GE(rig.clock.now_us(), 100000u);
  EXPECT_LE(rig.clock.now_us(), 101000u);
}

TEST(Mpu6050Driver, ScalesToSiUnits) {
  Rig rig;
  rig.imu.noise().accel_noise_sd_mps2 = 0.0;
  rig.imu.noise().gyro_noise_sd_radps = 0.0;
  rig.imu.set_specific_force({1.5, -2.0, 9.80665});
  rig.imu.set_angular_rate({0.5, -1.25, 3.0});
  rig.imu.set_temperature_c(31.0);
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  ImuSample s;
  ASSERT_TRUE(rig.read(s));
  // one LSB: 4.8e-3 m/s^2 at +-8 g, 1.07e-3 rad/s at +-2000 dps
  EXPECT_NEAR(s.accel_mps2.x, 1.5f, 5e-3f);
  EXPECT_NEAR(s.accel_mps2.y, -2.0f, 5e-3f);
  EXPECT_NEAR(s.accel_mps2.z, 9.80665f, 5e-3f);
  EXPECT_NEAR(s.gyro_radps.x, 0.5f, 1.2e-3f);
  EXPECT_NEAR(s.gyro_radps.y, -1.25f, 1.2e-3f);
  EXPECT_NEAR(s.gyro_radps.z, 3.0f, 1.2e-3f);
  EXPECT_NEAR(s.temperature_c, 31.0f, 0.01f);
}

TEST(Mpu6050Driver, OtherRangesScaleToo) {
  Rig rig;
  rig.imu.noise().accel_noise_sd_mps2 = 0.0;
  rig.imu.noise().gyro_noise_sd_radps = 0.0;
  rig.imu.set_specific_force({0.0, 0.0, -25.0});
  rig.imu.set_angular_rate({0.0, 0.0, -2.0});
  Mpu6050::Config cfg;
  cfg.accel = fc::drivers::mpu6050::AccelRange::g2;  // saturates at -2 g
  cfg.gyro = fc::drivers::mpu6050::GyroRange::dps250;  // saturates at -4.36 rad/s: -2 fits
  ASSERT_EQ(rig.driver.init(rig.clock, cfg), DeviceState::ok);
  ImuSample s;
  rig.imu.noise().accel_noise_sd_mps2 = 0.01;  // keep samples distinct
  ASSERT_TRUE(rig.read(s));
  EXPECT_NEAR(s.accel_mps2.z, -32768.0f / 16384.0f * 9.80665f, 0.01f);  // full-scale clamp
  EXPECT_NEAR(s.gyro_radps.z, -2.0f, 2e-4f);
}

TEST(Mpu6050Driver, WrongIdentityIsReportedAndNothingIsRead) {
  Rig rig;
  rig.imu.faults().wrong_identity = true;
  EXPECT_EQ(rig.driver.init(rig.clock), DeviceState::wrong_identity);
  ImuSample s;
  EXPECT_FALSE(rig.read(s));
  // A wrong part is left alone: no register was written.
  EXPECT_EQ(rig.imu.register_writes(), 0u);
}

TEST(Mpu6050Driver, MissingDeviceIsAbsent) {
  test_support::SimClock clock;
  emulators::bus::I2cBus empty_bus;
  test_support::I2cOverBus i2c{empty_bus, clock};
  Mpu6050 driver{i2c, 0x68};
  EXPECT_EQ(driver.init(clock), DeviceState::absent);
  EXPECT_EQ(driver.health().nacks, 1u);
}

TEST(Mpu6050Driver, NackInFlightIsCountedThenLost) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  ImuSample s;
  ASSERT_TRUE(rig.read(s));
  rig.imu.faults().no_answer = true;
  for (int i = 0; i < Mpu6050::kLossLimit - 1; ++i) EXPECT_FALSE(rig.read(s));
  EXPECT_EQ(rig.driver.health().state, DeviceState::failing);
  EXPECT_FALSE(rig.read(s));
  EXPECT_EQ(rig.driver.health().state, DeviceState::lost);
  EXPECT_EQ(rig.driver.health().nacks, static_cast<uint32_t>(Mpu6050::kLossLimit));
}

TEST(Mpu6050Driver, ShortGlitchRecovers) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  ImuSample s;
  rig.imu.faults().no_answer = true;
  EXPECT_FALSE(rig.read(s));
  EXPECT_EQ(rig.driver.health().state, DeviceState::failing);
  rig.imu.faults().no_answer = false;
  EXPECT_TRUE(rig.read(s));
  EXPECT_EQ(rig.driver.health().state, DeviceState::ok);
  EXPECT_EQ(rig.driver.health().nacks, 1u);
}

TEST(Mpu6050Driver, StuckBusTimesOutWithoutBlocking) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  rig.imu.faults().bus_stuck = true;
  const auto t0 = rig.clock.now_us();
  ImuSample s;
  EXPECT_FALSE(rig.driver.read(s));
  EXPECT_EQ(rig.clock.now_us() - t0, Mpu6050::kTimeoutUs);  // one timeout, then back to the loop
  EXPECT_EQ(rig.driver.health().timeouts, 1u);
}

TEST(Mpu6050Driver, FrozenDataIsDetectedAsStuck) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  ImuSample s;
  ASSERT_TRUE(rig.read(s));
  rig.imu.faults().frozen_data = true;
  int fresh = 0;
  for (int i = 0; i < Mpu6050::kStuckReads + 2; ++i) fresh += rig.read(s) ? 1 : 0;
  EXPECT_EQ(fresh, 0);
  EXPECT_EQ(rig.driver.health().state, DeviceState::lost);
  EXPECT_EQ(rig.driver.health().stuck_events, 1u);
}

TEST(Mpu6050Driver, NoisyLiveDataIsNeverTakenForStuck) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  ImuSample s;
  for (int i = 0; i < 2000; ++i) ASSERT_TRUE(rig.read(s)) << "read " << i;
  EXPECT_EQ(rig.driver.health().stuck_events, 0u);
}

}  // namespace
