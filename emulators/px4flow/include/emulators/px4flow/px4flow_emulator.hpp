#pragma once
// PX4Flow emulator (PX4Flow firmware's I2C interface, i2c_frame.h).
//
// Wire face: a 47-byte register space. 0x00..0x15 is i2c_frame (22 bytes),
// 0x16..0x2E is i2c_integral_frame (25 bytes), both little-endian:
//   integral frame: u16 frame_count_since_last_readout, s16 pixel_flow_x_integral
//   [rad*1e4], s16 pixel_flow_y_integral, s16 gyro_{x,y,z}_rate_integral [rad*1e4],
//   u32 integration_timespan [us], u32 sonar_timestamp [us], s16 ground_distance
//   [mm], s16 gyro_temperature [degC*100], u8 quality [0-255].
// A read that covers byte 0x16 restarts the integration, as on the sensor.
// The snapshot is taken when the read starts (register pointer set by the
// written byte, as PX4's driver does: write 0x16, read 25).
//
// Optical convention (sensor axes = body axes: x forward, y left, z up, the
// camera looking down -z). The reported flow is the angular rate of the image
// signed so that it equals the gyro for a rotation in place over a static
// floor:  flow_x = w_x + v_y / d,  flow_y = w_y - v_x / d,  d = distance along
// the optical axis = height / cos(tilt). A consumer recovers the body velocity
// as v_x = -d (flow_y - gyro_y), v_y = d (flow_x - gyro_x).
//
// Physical face: set_state(now, state) integrates the previous state up to
// now (piecewise constant), then holds the new one. The rig calls it at its
// physics rate. Texture quality 0..1 sets the reported quality; with no
// texture or out of the focus range the flow integral stays 0.
//
// Faults: wrong identity (another device at 0x42: every byte reads 0xFF),
// no answer (address NACK), bus stuck, frozen data (the same frame forever).
#include <array>
#include <cstdint>
#include <random>

#include "emulators/bus/targets.hpp"

namespace emulators::px4flow {

struct Vector3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

struct FlowState {
  Vector3 body_velocity_mps{};
  Vector3 body_rate_radps{};
  double height_m = 0.0;          // above the floor, vertical
  double tilt_cos = 1.0;          // cos of the angle between body z and world z
  double texture_quality = 1.0;   // 0 (blank floor) .. 1 (rich texture)
};

struct Params {
  double frame_rate_hz = 400.0;        // PX4Flow flow computation rate (Honegger 2013)
  double flow_noise_sd_radps = 0.02;   // per-frame image-rate noise
  double gyro_noise_sd_radps = 0.002;  // L3GD20 noise at 400 Hz
  double min_distance_m = 0.05;        // closer than this: no usable image
  double max_distance_m = 5.0;
  double temperature_c = 30.0;
  double focal_length_px = 666.7;      // 16 mm lens / (6 um pixels * 4x binning)
};

struct Faults {
  bool wrong_identity = false;
  bool no_answer = false;
  bool bus_stuck = false;
  bool frozen_data = false;
};

constexpr uint8_t kFrameReg = 0x00;
constexpr uint8_t kIntegralFrameReg = 0x16;
constexpr size_t kFrameSize = 22;
constexpr size_t kIntegralFrameSize = 25;

class Px4FlowEmulator final : public bus::I2cTarget {
 public:
  explicit Px4FlowEmulator(uint64_t seed, uint8_t address7 = 0x42);

  // --- physical face ---
  void set_state(bus::TimeUs now_us, const FlowState& state);
  Params& params() { return params_; }
  Faults& faults() { return faults_; }

  // --- wire face ---
  uint8_t address7() const override { return address7_; }
  bus::Reply transfer(bus::TimeUs now_us, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                      size_t n_rx) override;

 private:
  void integrate_to(bus::TimeUs now_us);
  void build_snapshot(bus::TimeUs now_us);
  uint8_t quality() const;

  uint8_t address7_;
  Params params_{};
  Faults faults_{};
  FlowState state_{};
  std::mt19937_64 rng_;

  bus::TimeUs last_update_us_ = 0;
  bus::TimeUs readout_start_us_ = 0;
  double frame_phase_ = 0.0;      // fractional frames not yet counted
  uint32_t frames_total_ = 0;
  uint32_t frames_since_readout_ = 0;
  double flow_int_[2] = {0.0, 0.0};
  double gyro_int_[3] = {0.0, 0.0, 0.0};
  std::array<uint8_t, kFrameSize + kIntegralFrameSize> snapshot_{};
  bool have_snapshot_ = false;
  uint8_t pointer_ = 0;
};

}  // namespace emulators::px4flow
