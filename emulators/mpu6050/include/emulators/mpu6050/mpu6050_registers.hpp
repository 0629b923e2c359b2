#pragma once
// MPU-6000/MPU-6050 register map, from InvenSense "MPU-6000 and MPU-6050
// Register Map and Descriptions" RM-MPU-6000A-00 rev 4.2 (section numbers in
// the comments). The emulator's own copy: emulators never include firmware.
#include <cstdint>

namespace emulators::mpu6050 {

enum class Reg : uint8_t {
  smplrt_div = 0x19,     // 4.2  sample rate = gyro output rate / (1 + div)
  config = 0x1A,         // 4.3  DLPF_CFG [2:0]
  gyro_config = 0x1B,    // 4.4  FS_SEL [4:3]
  accel_config = 0x1C,   // 4.5  AFS_SEL [4:3]
  int_pin_cfg = 0x37,    // 4.15
  int_enable = 0x38,     // 4.16
  int_status = 0x3A,     // 4.17 DATA_RDY_INT bit 0
  accel_xout_h = 0x3B,   // 4.18 accel X,Y,Z, TEMP (4.19), gyro X,Y,Z (4.20): 14 bytes big-endian
  gyro_zout_l = 0x48,
  signal_path_reset = 0x68,  // 4.26
  user_ctrl = 0x6A,      // 4.27
  pwr_mgmt_1 = 0x6B,     // 4.28 DEVICE_RESET bit 7, SLEEP bit 6, CLKSEL [2:0]
  pwr_mgmt_2 = 0x6C,     // 4.29
  who_am_i = 0x75,       // 4.32 reads 0x68
};
static_assert(sizeof(Reg) == 1, "register addresses are one byte");

constexpr uint8_t kWhoAmI = 0x68;
constexpr uint8_t kPwrMgmt1Reset = 0x40;  // 4.28: SLEEP set after reset
constexpr uint8_t kDeviceResetBit = 0x80;
constexpr uint8_t kSleepBit = 0x40;
constexpr uint8_t kBurstLength = 14;      // 0x3B..0x48

}  // namespace emulators::mpu6050
