#include "emulators/mpu6050/mpu6050_emulator.hpp"

#include <algorithm>
#include <cmath>

namespace emulators::mpu6050 {
namespace {

constexpr double kStandardGravity = 9.80665;
constexpr double kPi = 3.14159265358979323846;

uint8_t idx(Reg r) { return static_cast<uint8_t>(r); }

bool read_only(uint8_t reg) {
  return reg == idx(Reg::who_am_i) || reg == idx(Reg::int_status) ||
         (reg >= idx(Reg::accel_xout_h) && reg <= idx(Reg::gyro_zout_l));
}

int16_t saturate(double lsb) {
  const double r = std::round(lsb);
  return static_cast<int16_t>(std::clamp(r, -32768.0, 32767.0));
}

}  // namespace

Mpu6050Emulator::Mpu6050Emulator(uint64_t seed, uint8_t address7)
    : address7_(address7), rng_(seed) {
  reset_registers();
}

void Mpu6050Emulator::reset_registers() {
  regs_.fill(0);
  regs_[idx(Reg::pwr_mgmt_1)] = kPwrMgmt1Reset;
  regs_[idx(Reg::who_am_i)] = kWhoAmI;
  sample_.fill(0);
  have_sample_ = false;
}

uint32_t Mpu6050Emulator::sample_rate_hz() const {
  const uint8_t dlpf = regs_[idx(Reg::config)] & 0x07;
  const uint32_t gyro_output_hz = (dlpf == 0 || dlpf == 7) ? 8000 : 1000;  // 4.2
  return gyro_output_hz / (1u + regs_[idx(Reg::smplrt_div)]);
}

double Mpu6050Emulator::accel_lsb_per_mps2() const {
  const uint8_t afs = (regs_[idx(Reg::accel_config)] >> 3) & 0x03;  // 4.5: 16384 >> AFS_SEL per g
  return (16384.0 / static_cast<double>(1u << afs)) / kStandardGravity;
}

double Mpu6050Emulator::gyro_lsb_per_radps() const {
  const uint8_t fs = (regs_[idx(Reg::gyro_config)] >> 3) & 0x03;  // 4.4: 131 >> FS_SEL per deg/s
  return (131.0 / static_cast<double>(1u << fs)) * 180.0 / kPi;
}

void Mpu6050Emulator::update_sample(bus::TimeUs now_us) {
  if (faults_.frozen_data && have_sample_) return;
  if ((regs_[idx(Reg::pwr_mgmt_1)] & kSleepBit) != 0) return;  // sleeping: registers hold
  const uint64_t period_us = 1000000u / std::max<uint32_t>(sample_rate_hz(), 1);
  const uint64_t index = now_us / period_us;
  if (have_sample_ && index == sample_index_) return;  // same sample period: same data
  sample_index_ = index;
  have_sample_ = true;

  std::normal_distribution<double> unit(0.0, 1.0);
  const double a_lsb = accel_lsb_per_mps2();
  const double g_lsb = gyro_lsb_per_radps();
  const double accel[3] = {
      specific_force_.x + noise_.accel_bias_mps2.x + noise_.accel_noise_sd_mps2 * unit(rng_),
      specific_force_.y + noise_.accel_bias_mps2.y + noise_.accel_noise_sd_mps2 * unit(rng_),
      specific_force_.z + noise_.accel_bias_mps2.z + noise_.accel_noise_sd_mps2 * unit(rng_)};
  const double gyro[3] = {
      angular_rate_.x + noise_.gyro_bias_radps.x + noise_.gyro_noise_sd_radps * unit(rng_),
      angular_rate_.y + noise_.gyro_bias_radps.y + noise_.gyro_noise_sd_radps * unit(rng_),
      angular_rate_.z + noise_.gyro_bias_radps.z + noise_.gyro_noise_sd_radps * unit(rng_)};
  int16_t words[7];
  for (int i = 0; i < 3; ++i) words[i] = saturate(accel[i] * a_lsb);
  words[3] = saturate((temperature_c_ - 36.53) * 340.0);  // 4.18: T = raw/340 + 36.53
  for (int i = 0; i < 3; ++i) words[4 + i] = saturate(gyro[i] * g_lsb);
  for (int i = 0; i < 7; ++i) {
    const auto u = static_cast<uint16_t>(words[i]);
    sample_[2 * i] = static_cast<uint8_t>(u >> 8);
    sample_[2 * i + 1] = static_cast<uint8_t>(u & 0xFF);
  }
  regs_[idx(Reg::int_status)] |= 0x01;  // DATA_RDY_INT
}

void Mpu6050Emulator::write_register(bus::TimeUs now_us, uint8_t reg, uint8_t value) {
  ++register_writes_;
  if (reg >= regs_.size() || read_only(reg)) return;
  if (reg == idx(Reg::pwr_mgmt_1) && (value & kDeviceResetBit) != 0) {
    reset_registers();
    reset_until_us_ = now_us + reset_time_us;
    return;
  }
  regs_[reg] = value;
}

uint8_t Mpu6050Emulator::read_register(uint8_t reg) const {
  if (reg >= regs_.size()) return 0;
  if (reg >= idx(Reg::accel_xout_h) && reg <= idx(Reg::gyro_zout_l))
    return sample_[reg - idx(Reg::accel_xout_h)];
  if (reg == idx(Reg::who_am_i)) return faults_.wrong_identity ? kWrongWhoAmI : kWhoAmI;
  return regs_[reg];
}

bus::Reply Mpu6050Emulator::transfer(bus::TimeUs now_us, const uint8_t* tx, size_t n_tx,
                                     uint8_t* rx, size_t n_rx) {
  if (faults_.bus_stuck) return bus::Reply::stuck;
  if (faults_.no_answer || now_us < reset_until_us_) return bus::Reply::nack_address;
  if (n_tx > 0) {
    pointer_ = tx[0];
    for (size_t i = 1; i < n_tx; ++i) write_register(now_us, pointer_++, tx[i]);
  }
  if (n_rx > 0) {
    update_sample(now_us);
    for (size_t i = 0; i < n_rx; ++i) rx[i] = read_register(pointer_++);
    // 4.17: INT_STATUS clears when read
    const uint8_t first = static_cast<uint8_t>(pointer_ - n_rx);
    if (first <= idx(Reg::int_status) && pointer_ > idx(Reg::int_status))
      regs_[idx(Reg::int_status)] &= static_cast<uint8_t>(~0x01);
  }
  return bus::Reply::ack;
}

}  // namespace emulators::mpu6050
