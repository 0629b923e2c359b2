#pragma once
// MPU6050 driver: identity check, reset, clock source, sample rate, DLPF and
// full-scale ranges (each read back after writing), then one 14-byte burst
// read per control cycle, scaled to SI units in the body frame (the chip's
// axes are the body axes: x forward, y left, z up).
//
// A missing device, a wrong WHO_AM_I, a register that does not read back,
// failed reads and frozen data (14 identical bytes for kStuckReads reads in a
// row: a live MEMS sensor's noise never repeats that long) are all reported
// through health(); none of them blocks: each transfer has a timeout.
#include <cstdint>

#include "fc/drivers/device_health.hpp"
#include "fc/drivers/mpu6050_registers.hpp"
#include "fc/math/vec3.hpp"
#include "hal/clock.hpp"
#include "hal/i2c.hpp"

namespace fc::drivers {

struct ImuSample {
  math::Vec3 accel_mps2;   // specific force, body frame
  math::Vec3 gyro_radps;   // angular rate, body frame
  float temperature_c = 0.0f;
};

class Mpu6050 {
 public:
  struct Config {
    uint8_t dlpf_cfg = 3;      // 4.3: accel 44 Hz / gyro 42 Hz bandwidth, 1 kHz gyro output
    uint8_t smplrt_div = 0;    // 4.2: 1 kHz / (1 + 0) = 1 kHz sample rate
    mpu6050::GyroRange gyro = mpu6050::GyroRange::dps2000;
    mpu6050::AccelRange accel = mpu6050::AccelRange::g8;
  };
  static constexpr uint32_t kTimeoutUs = 1000;   // a 14-byte read at 400 kHz takes ~450 us
  static constexpr uint16_t kStuckReads = 20;
  static constexpr uint16_t kLossLimit = 10;     // consecutive failed reads -> lost

  Mpu6050(hal::I2cMaster& bus, uint8_t addr7) : bus_(bus), addr7_(addr7) {}

  // Bounded: at most the datasheet's reset wait plus a few transfers.
  DeviceState init(hal::Clock& clock, const Config& config);
  DeviceState init(hal::Clock& clock) { return init(clock, Config{}); }
  // One burst read. False (and counted) when the device did not deliver a
  // fresh, plausible sample.
  bool read(ImuSample& out);

  const DeviceHealth& health() const { return health_; }
  float accel_mps2_per_lsb() const { return accel_scale_; }
  float gyro_radps_per_lsb() const { return gyro_scale_; }

 private:
  bool write_checked(mpu6050::Reg reg, uint8_t value);

  hal::I2cMaster& bus_;
  uint8_t addr7_;
  DeviceHealth health_{};
  float accel_scale_ = 0.0f;
  float gyro_scale_ = 0.0f;
  uint8_t last_raw_[mpu6050::kBurstLength] = {};
  uint16_t identical_reads_ = 0;
};

}  // namespace fc::drivers
