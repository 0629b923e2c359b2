#pragma once
// MPU-6000/MPU-6050 register map as the driver uses it, from InvenSense
// RM-MPU-6000A-00 rev 4.2 (section numbers) and PS-MPU-6000A-00 rev 3.4.
#include <cstdint>

namespace fc::drivers::mpu6050 {

enum class Reg : uint8_t {
  smplrt_div = 0x19,    // 4.2
  config = 0x1A,        // 4.3  DLPF_CFG [2:0]
  gyro_config = 0x1B,   // 4.4  FS_SEL [4:3]
  accel_config = 0x1C,  // 4.5  AFS_SEL [4:3]
  accel_xout_h = 0x3B,  // 4.18-4.20: accel xyz, temp, gyro xyz, big-endian
  pwr_mgmt_1 = 0x6B,    // 4.28
  who_am_i = 0x75,      // 4.32
};
static_assert(sizeof(Reg) == 1, "register addresses are one byte");

constexpr uint8_t kWhoAmI = 0x68;
constexpr uint8_t kDeviceReset = 0x80;      // PWR_MGMT_1.DEVICE_RESET
constexpr uint8_t kClockPllGyroX = 0x01;    // PWR_MGMT_1.CLKSEL = 1, SLEEP = 0 (PS 6.3 recommends a gyro reference)
constexpr uint32_t kResetWaitUs = 100000;   // PS 6.3: start-up time for register access 100 ms
constexpr uint8_t kBurstLength = 14;

enum class GyroRange : uint8_t { dps250 = 0, dps500 = 1, dps1000 = 2, dps2000 = 3 };
enum class AccelRange : uint8_t { g2 = 0, g4 = 1, g8 = 2, g16 = 3 };

}  // namespace fc::drivers::mpu6050
