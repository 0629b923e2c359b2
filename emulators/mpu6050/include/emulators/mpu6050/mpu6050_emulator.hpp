#pragma once
// MPU6050 emulator.
//
// Wire face (emulators::bus::I2cTarget): the register file of the register
// map; writes auto-increment, burst reads of 0x3B..0x48 return the current
// sample big-endian, scaled by the full-scale ranges the master configured.
// DEVICE_RESET restores the reset values; the device then refuses access
// (address NACK) for reset_time_us, taken from the product specification's
// 100 ms start-up time. A new sample is produced every 1/sample-rate, with the
// sample rate computed from SMPLRT_DIV and DLPF_CFG as in register map 4.2.
// The DLPF's frequency response is not modelled: a sample is the true value
// at its sample instant plus bias and white noise.
//
// Physical face (set by the rig from the Bullet state, or by a test): the true
// specific force (acceleration minus gravity, so +9.81 on z when level at rest)
// in the sensor frame, the true angular rate, and the die temperature. The
// FC mounts the chip with its axes on the body axes (x forward, y left, z up).
//
// Fault knobs: wrong identity (WHO_AM_I reads another part's value), no answer
// (address NACK: disconnected), bus stuck (SDA held: the master times out),
// frozen data (the sample registers stop updating).
#include <array>
#include <cstdint>
#include <random>

#include "emulators/bus/targets.hpp"
#include "emulators/mpu6050/mpu6050_registers.hpp"

namespace emulators::mpu6050 {

struct Vector3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

struct NoiseModel {
  double accel_noise_sd_mps2 = 0.03;     // PS 6.2: 400 ug/sqrt(Hz) over a 44 Hz DLPF
  double gyro_noise_sd_radps = 0.001;    // PS 6.1: 0.005 dps/sqrt(Hz) over 42 Hz
  Vector3 accel_bias_mps2{};
  Vector3 gyro_bias_radps{};
};

struct Faults {
  bool wrong_identity = false;  // WHO_AM_I reads kWrongWhoAmI
  bool no_answer = false;       // every transaction: address NACK
  bool bus_stuck = false;       // every transaction: the bus hangs (Reply::stuck)
  bool frozen_data = false;     // sample registers keep their last value
};
constexpr uint8_t kWrongWhoAmI = 0x70;  // what an MPU-6500 answers

class Mpu6050Emulator final : public bus::I2cTarget {
 public:
  explicit Mpu6050Emulator(uint64_t seed, uint8_t address7 = 0x68);

  // --- physical face (SI units, sensor frame) ---
  void set_specific_force(const Vector3& f_mps2) { specific_force_ = f_mps2; }
  void set_angular_rate(const Vector3& w_radps) { angular_rate_ = w_radps; }
  void set_temperature_c(double t) { temperature_c_ = t; }
  NoiseModel& noise() { return noise_; }
  Faults& faults() { return faults_; }
  uint64_t reset_time_us = 100000;

  // --- inspection for tests and logs ---
  uint8_t register_value(Reg r) const { return regs_[static_cast<uint8_t>(r)]; }
  uint32_t sample_rate_hz() const;
  double accel_lsb_per_mps2() const;
  double gyro_lsb_per_radps() const;
  uint32_t register_writes() const { return register_writes_; }

  // --- wire face ---
  uint8_t address7() const override { return address7_; }
  bus::Reply transfer(bus::TimeUs now_us, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                      size_t n_rx) override;

 private:
  void reset_registers();
  void write_register(bus::TimeUs now_us, uint8_t reg, uint8_t value);
  uint8_t read_register(uint8_t reg) const;
  void update_sample(bus::TimeUs now_us);

  uint8_t address7_;
  std::array<uint8_t, 128> regs_{};
  std::array<uint8_t, kBurstLength> sample_{};  // 0x3B..0x48 as read
  uint8_t pointer_ = 0;
  bus::TimeUs reset_until_us_ = 0;
  bool have_sample_ = false;
  uint64_t sample_index_ = 0;
  uint32_t register_writes_ = 0;

  Vector3 specific_force_{0.0, 0.0, 9.80665};
  Vector3 angular_rate_{};
  double temperature_c_ = 25.0;
  NoiseModel noise_{};
  Faults faults_{};
  std::mt19937_64 rng_;
};

}  // namespace emulators::mpu6050
