// Attitude estimation: convergence from a wrong (level) start while the
// vehicle stands tilted, with MPU6050 samples through the emulator and driver.
#include "fc/estimation/attitude_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "emulators/bus/i2c_bus.hpp"
#include "emulators/mpu6050/mpu6050_emulator.hpp"
#include "fc/drivers/mpu6050.hpp"
#include "test_support/i2c_over_bus.hpp"

namespace {

using fc::estimation::AttitudeFilter;
using fc::math::Quat;

struct ImuRig {
  test_support::SimClock clock;
  emulators::bus::I2cBus bus;
  emulators::mpu6050::Mpu6050Emulator imu{5};
  test_support::I2cOverBus i2c{bus, clock};
  fc::drivers::Mpu6050 driver{i2c, 0x68};
  ImuRig() {
    bus.attach(imu);
    EXPECT_EQ(driver.init(clock), fc::drivers::DeviceState::ok);
  }
  // A vehicle standing still at this attitude: specific force = R^T * (0, 0, g).
  void stand_at(const Quat& truth) {
    const auto up = truth.rotate_inverse({0.0f, 0.0f, 9.80665f});
    imu.set_specific_force({up.x, up.y, up.z});
  }
};

// Tilt error: the angle between the estimated and the true "up" seen from the
// body (yaw is not observable from an accelerometer).
float tilt_error(const Quat& estimate, const Quat& truth) {
  const auto a = estimate.rotate_inverse({0.0f, 0.0f, 1.0f});
  const auto b = truth.rotate_inverse({0.0f, 0.0f, 1.0f});
  return std::acos(std::fmin(1.0f, fc::math::dot(a, b)));
}

TEST(AttitudeFilter, ConvergesFromALevelGuessToATiltedTruth) {
  ImuRig rig;
  const Quat truth = Quat::from_euler(0.5f, -0.35f, 0.0f);  // 29 deg roll, 20 deg pitch
  rig.stand_at(truth);
  AttitudeFilter filter({1.0f, 0.05f, 1.5f});
  filter.reset(Quat{});
  fc::drivers::ImuSample s;
  float error_at_1s = 0.0f;
  for (int i = 1; i <= 5 * 500; ++i) {
    rig.clock.advance_us(2000);
    ASSERT_TRUE(rig.driver.read(s));
    filter.update(s.gyro_radps, s.accel_mps2, 0.002f);
    if (i == 500) error_at_1s = tilt_error(filter.attitude(), truth);
  }
  const float error_at_5s = tilt_error(filter.attitude(), truth);
  EXPECT_LT(error_at_1s, 0.61f * 0.6f);  // an exponential approach, 1/s: well under way after 1 s
  EXPECT_LT(error_at_5s, 0.6f * 3.14159f / 180.0f);  // within 0.6 deg
}

TEST(AttitudeFilter, LearnsGyroBiasSoTheLevelAttitudeDoesNotDrift) {
  ImuRig rig;
  rig.stand_at(Quat{});
  rig.imu.noise().gyro_bias_radps = {0.02, -0.015, 0.0};
  AttitudeFilter filter({1.0f, 0.05f, 1.5f});
  filter.reset(Quat{});
  fc::drivers::ImuSample s;
  for (int i = 0; i < 60 * 500; ++i) {
    rig.clock.advance_us(2000);
    ASSERT_TRUE(rig.driver.read(s));
    filter.update(s.gyro_radps, s.accel_mps2, 0.002f);
  }
  EXPECT_NEAR(filter.gyro_bias().x, 0.02f, 0.003f);
  EXPECT_NEAR(filter.gyro_bias().y, -0.015f, 0.003f);
  EXPECT_NEAR(filter.attitude().roll(), 0.0f, 0.005f);
  EXPECT_NEAR(filter.attitude().pitch(), 0.0f, 0.005f);
}

TEST(AttitudeFilter, IgnoresTheAccelerometerWhileItReadsFarFromG) {
  AttitudeFilter filter({1.0f, 0.05f, 1.5f});
  filter.reset(Quat{});
  // 2 g sideways push: not gravity; the level attitude must stay level.
  for (int i = 0; i < 500; ++i) filter.update({0.0f, 0.0f, 0.0f}, {19.6f, 0.0f, 9.8f}, 0.002f);
  EXPECT_FALSE(filter.accel_used());
  EXPECT_NEAR(filter.attitude().pitch(), 0.0f, 1e-4f);
}

}  // namespace
