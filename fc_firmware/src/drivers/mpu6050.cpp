#include "fc/drivers/mpu6050.hpp"

namespace fc::drivers {
namespace {

constexpr uint8_t r(mpu6050::Reg reg) { return static_cast<uint8_t>(reg); }

int16_t be16(const uint8_t* p) {
  return static_cast<int16_t>(static_cast<uint16_t>((p[0] << 8) | p[1]));
}

}  // namespace

bool Mpu6050::write_checked(mpu6050::Reg reg, uint8_t value) {
  if (!health_.record(bus_.write_reg(addr7_, r(reg), value, kTimeoutUs), kLossLimit)) return false;
  uint8_t back = 0;
  if (!health_.record(bus_.read_regs(addr7_, r(reg), &back, 1, kTimeoutUs), kLossLimit)) return false;
  return back == value;
}

DeviceState Mpu6050::init(hal::Clock& clock, const Config& config) {
  health_.state = DeviceState::not_started;
  uint8_t who = 0;
  if (!health_.record(bus_.read_regs(addr7_, r(mpu6050::Reg::who_am_i), &who, 1, kTimeoutUs), kLossLimit))
    return health_.state = DeviceState::absent;
  if (who != mpu6050::kWhoAmI) return health_.state = DeviceState::wrong_identity;

  if (!health_.record(bus_.write_reg(addr7_, r(mpu6050::Reg::pwr_mgmt_1), mpu6050::kDeviceReset, kTimeoutUs),
                      kLossLimit))
    return health_.state = DeviceState::absent;
  clock.sleep_until_us(clock.now_us() + mpu6050::kResetWaitUs);

  const uint8_t gyro_cfg = static_cast<uint8_t>(static_cast<uint8_t>(config.gyro) << 3);
  const uint8_t accel_cfg = static_cast<uint8_t>(static_cast<uint8_t>(config.accel) << 3);
  const bool configured = write_checked(mpu6050::Reg::pwr_mgmt_1, mpu6050::kClockPllGyroX) &&
                          write_checked(mpu6050::Reg::smplrt_div, config.smplrt_div) &&
                          write_checked(mpu6050::Reg::config, static_cast<uint8_t>(config.dlpf_cfg & 0x07)) &&
                          write_checked(mpu6050::Reg::gyro_config, gyro_cfg) &&
                          write_checked(mpu6050::Reg::accel_config, accel_cfg);
  if (!configured) return health_.state = DeviceState::config_failed;

  // 4.4/4.5: 131 LSB/(deg/s) and 16384 LSB/g at the smallest range, halving per step.
  constexpr float kG = 9.80665f;
  constexpr float kDegToRad = 3.14159265358979f / 180.0f;
  accel_scale_ = kG * static_cast<float>(1u << static_cast<uint8_t>(config.accel)) / 16384.0f;
  gyro_scale_ = kDegToRad * static_cast<float>(1u << static_cast<uint8_t>(config.gyro)) / 131.0f;
  identical_reads_ = 0;
  health_.consecutive_failures = 0;
  return health_.state = DeviceState::ok;
}

bool Mpu6050::read(ImuSample& out) {
  if (!health_.usable()) return false;
  uint8_t raw[mpu6050::kBurstLength];
  if (!health_.record(bus_.read_regs(addr7_, r(mpu6050::Reg::accel_xout_h), raw, sizeof raw, kTimeoutUs),
                      kLossLimit))
    return false;

  bool same = true;
  for (uint8_t i = 0; i < mpu6050::kBurstLength; ++i) {
    if (raw[i] != last_raw_[i]) same = false;
    last_raw_[i] = raw[i];
  }
  if (same) {
    if (++identical_reads_ >= kStuckReads) {
      if (health_.state != DeviceState::lost) ++health_.stuck_events;
      health_.state = DeviceState::lost;
    }
    return false;  // a repeated sample carries no new information
  }
  identical_reads_ = 0;

  out.accel_mps2 = {static_cast<float>(be16(raw + 0)) * accel_scale_,
                    static_cast<float>(be16(raw + 2)) * accel_scale_,
                    static_cast<float>(be16(raw + 4)) * accel_scale_};
  out.temperature_c = static_cast<float>(be16(raw + 6)) / 340.0f + 36.53f;  // 4.18
  out.gyro_radps = {static_cast<float>(be16(raw + 8)) * gyro_scale_,
                    static_cast<float>(be16(raw + 10)) * gyro_scale_,
                    static_cast<float>(be16(raw + 12)) * gyro_scale_};
  return true;
}

}  // namespace fc::drivers
