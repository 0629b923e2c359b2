#include "emulators/px4flow/px4flow_emulator.hpp"

#include <algorithm>
#include <cmath>

namespace emulators::px4flow {
namespace {

int16_t sat16(double v) {
  return static_cast<int16_t>(std::clamp(std::round(v), -32768.0, 32767.0));
}

void put16(uint8_t* p, int32_t v) {
  const auto u = static_cast<uint16_t>(v);
  p[0] = static_cast<uint8_t>(u & 0xFF);
  p[1] = static_cast<uint8_t>(u >> 8);
}

void put32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}

}  // namespace

Px4FlowEmulator::Px4FlowEmulator(uint64_t seed, uint8_t address7) : address7_(address7), rng_(seed) {}

uint8_t Px4FlowEmulator::quality() const {
  const double d = state_.height_m / std::max(state_.tilt_cos, 1e-3);
  if (d < params_.min_distance_m || d > params_.max_distance_m) return 0;
  return static_cast<uint8_t>(std::clamp(std::round(255.0 * state_.texture_quality), 0.0, 255.0));
}

void Px4FlowEmulator::integrate_to(bus::TimeUs now_us) {
  if (now_us <= last_update_us_) return;
  const double dt = static_cast<double>(now_us - last_update_us_) * 1e-6;
  last_update_us_ = now_us;

  // Whole camera frames in this interval; each carries its own noise.
  frame_phase_ += dt * params_.frame_rate_hz;
  const auto frames = static_cast<uint32_t>(frame_phase_);
  frame_phase_ -= frames;
  frames_total_ += frames;
  frames_since_readout_ += frames;

  const Vector3& w = state_.body_rate_radps;
  const Vector3& v = state_.body_velocity_mps;
  const double d = state_.height_m / std::max(state_.tilt_cos, 1e-3);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double per_frame_dt = 1.0 / params_.frame_rate_hz;
  const double frame_noise = std::sqrt(static_cast<double>(frames)) * per_frame_dt;
  for (int i = 0; i < 3; ++i) {
    const double rate = i == 0 ? w.x : (i == 1 ? w.y : w.z);
    gyro_int_[i] += rate * dt + params_.gyro_noise_sd_radps * frame_noise * unit(rng_);
  }
  if (quality() > 0) {
    flow_int_[0] += (w.x + v.y / d) * dt + params_.flow_noise_sd_radps * frame_noise * unit(rng_);
    flow_int_[1] += (w.y - v.x / d) * dt + params_.flow_noise_sd_radps * frame_noise * unit(rng_);
  }
}

void Px4FlowEmulator::set_state(bus::TimeUs now_us, const FlowState& state) {
  integrate_to(now_us);
  state_ = state;
}

void Px4FlowEmulator::build_snapshot(bus::TimeUs now_us) {
  integrate_to(now_us);
  uint8_t* f = snapshot_.data();
  const double d = state_.height_m / std::max(state_.tilt_cos, 1e-3);
  const uint8_t q = quality();
  // i2c_frame: the latest single-frame values (velocities in the body frame).
  const double fx = q > 0 ? state_.body_rate_radps.x + state_.body_velocity_mps.y / d : 0.0;
  const double fy = q > 0 ? state_.body_rate_radps.y - state_.body_velocity_mps.x / d : 0.0;
  put16(f + 0, static_cast<int32_t>(frames_total_ & 0xFFFF));
  put16(f + 2, sat16(10.0 * fx / params_.frame_rate_hz * params_.focal_length_px));  // pixels*10
  put16(f + 4, sat16(10.0 * fy / params_.frame_rate_hz * params_.focal_length_px));
  put16(f + 6, q > 0 ? sat16(1000.0 * state_.body_velocity_mps.x) : 0);  // mm/s
  put16(f + 8, q > 0 ? sat16(1000.0 * state_.body_velocity_mps.y) : 0);
  put16(f + 10, q);
  put16(f + 12, sat16(1000.0 * state_.body_rate_radps.x));  // rad/s*1000 (this emulator's reading)
  put16(f + 14, sat16(1000.0 * state_.body_rate_radps.y));
  put16(f + 16, sat16(1000.0 * state_.body_rate_radps.z));
  f[18] = 0;  // gyro_range: not modelled
  f[19] = 0;  // sonar_timestamp ms
  put16(f + 20, sat16(1000.0 * d));

  uint8_t* g = snapshot_.data() + kFrameSize;
  put16(g + 0, static_cast<int32_t>(std::min<uint32_t>(frames_since_readout_, 0xFFFF)));
  put16(g + 2, sat16(flow_int_[0] * 1e4));
  put16(g + 4, sat16(flow_int_[1] * 1e4));
  put16(g + 6, sat16(gyro_int_[0] * 1e4));
  put16(g + 8, sat16(gyro_int_[1] * 1e4));
  put16(g + 10, sat16(gyro_int_[2] * 1e4));
  put32(g + 12, static_cast<uint32_t>(now_us - readout_start_us_));
  put32(g + 16, 0);
  put16(g + 20, sat16(1000.0 * d));
  put16(g + 22, sat16(100.0 * params_.temperature_c));
  g[24] = q;
  have_snapshot_ = true;
}

bus::Reply Px4FlowEmulator::transfer(bus::TimeUs now_us, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                                     size_t n_rx) {
  if (faults_.bus_stuck) return bus::Reply::stuck;
  if (faults_.no_answer) return bus::Reply::nack_address;
  if (n_tx > 0) pointer_ = tx[0];  // the sensor has no writable registers
  if (n_rx == 0) return bus::Reply::ack;
  if (faults_.wrong_identity) {
    std::fill(rx, rx + n_rx, uint8_t{0xFF});
    return bus::Reply::ack;
  }
  if (!(faults_.frozen_data && have_snapshot_)) build_snapshot(now_us);
  bool covered_integral = false;
  for (size_t i = 0; i < n_rx; ++i) {
    const size_t at = static_cast<size_t>(pointer_) + i;
    rx[i] = at < snapshot_.size() ? snapshot_[at] : 0;
    if (at == kIntegralFrameReg) covered_integral = true;
  }
  pointer_ = static_cast<uint8_t>(pointer_ + n_rx);
  if (covered_integral && !faults_.frozen_data) {
    integrate_to(now_us);
    frames_since_readout_ = 0;
    flow_int_[0] = flow_int_[1] = 0.0;
    gyro_int_[0] = gyro_int_[1] = gyro_int_[2] = 0.0;
    readout_start_us_ = now_us;
  }
  return bus::Reply::ack;
}

}  // namespace emulators::px4flow
