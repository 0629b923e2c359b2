#include "fc/estimation/estimator.hpp"

#include <cmath>

namespace fc::estimation {

using math::Vec3;

Estimator::Estimator(const Params& p)
    : params_(p),
      attitude_({p.mahony_kp, p.mahony_ki, p.accel_trust_band_mps2}),
      height_({p.height_gain_pos, p.height_gain_vel, p.height_gain_bias}) {}

void Estimator::reset(const drivers::ImuSample& s) {
  attitude_.reset_from_accel(s.accel_mps2);
  height_.reset(0.0f);
  state_ = StateEstimate{};
  state_.attitude = attitude_.attitude();
  have_range_ = have_flow_ = false;
}

void Estimator::on_imu(const drivers::ImuSample& s, float dt) {
  attitude_.update(s.gyro_radps, s.accel_mps2, dt, own_accel_world_);
  const math::Quat& q = attitude_.attitude();
  Vec3 a_world = q.rotate(s.accel_mps2);
  a_world.z -= math::kGravity;
  height_.predict(a_world.z, dt);

  state_.velocity_mps.x += a_world.x * dt;
  state_.velocity_mps.y += a_world.y * dt;
  state_.attitude = q;
  state_.rate_radps = attitude_.rate();
  state_.accel_world_mps2 = a_world;
  state_.height_m = height_.height_m();
  state_.climb_rate_mps = height_.climb_rate_mps();
  state_.velocity_mps.z = state_.climb_rate_mps;
  state_.position_m.x += state_.velocity_mps.x * dt;
  state_.position_m.y += state_.velocity_mps.y * dt;
  state_.position_m.z = state_.height_m;
}

void Estimator::on_range(const drivers::RangeSample& s) {
  const float cos_tilt = attitude_.attitude().rotate({0.0f, 0.0f, 1.0f}).z;
  if (cos_tilt < 0.5f) return;  // tilted past 60 degrees: the beam misses the floor below
  const float dt = have_range_ ? static_cast<float>(s.measured_us - last_range_us_) * 1e-6f : 0.2f;
  const float measured_m = s.range_m * cos_tilt;
  if (!have_range_) height_.reset(measured_m);
  last_range_us_ = s.measured_us;  // the ranger is alive, whether or not the reading is used
  have_range_ = true;
  // Innovation gate: the downward ranger also sees what passes under the
  // vehicle (an intruder, a table). Such a reading is ignored and counted;
  // one that persists for ranger_relock_ms is a new floor level and is used.
  const bool outside = params_.ranger_gate_m > 0.0f &&
                       std::fabs(measured_m - height_.height_m()) > params_.ranger_gate_m;
  if (outside) {
    if (!gated_) { gated_ = true; gated_since_us_ = s.measured_us; }
    const auto relock_us = static_cast<hal::TimeUs>(params_.ranger_relock_ms * 1000.0f);
    if (s.measured_us - gated_since_us_ < relock_us) {
      ++ranger_rejected_;
      return;
    }
    height_.rebase(measured_m);  // a new floor level: jump to it rather than fly a transient
    gated_ = false;
  } else {
    gated_ = false;
  }
  height_.correct(measured_m, dt);
  state_.height_m = height_.height_m();
  state_.climb_rate_mps = height_.climb_rate_mps();
}

void Estimator::on_flow(const drivers::FlowSample& s, hal::TimeUs now_us) {
  const FlowLimits limits{params_.flow_min_quality, params_.flow_min_height_m, params_.flow_max_height_m};
  last_flow_ = flow_velocity(s, attitude_.attitude(), state_.height_m, state_.climb_rate_mps, limits);
  Vec3 measured;
  if (last_flow_.valid) {
    measured = last_flow_.world_mps;
    if (have_flow_velocity_ && s.dt_s > 0.0f) {
      // 2 Hz first-order low-pass of the flow velocity's derivative
      const Vec3 a_raw = (measured - last_flow_world_) / s.dt_s;
      const float alpha = s.dt_s / (s.dt_s + 1.0f / (2.0f * math::kPi * 2.0f));
      own_accel_world_.x += alpha * (a_raw.x - own_accel_world_.x);
      own_accel_world_.y += alpha * (a_raw.y - own_accel_world_.y);
    }
    last_flow_world_ = measured;
    have_flow_velocity_ = true;
  } else if (have_range_ && state_.height_m < params_.flow_min_height_m) {
    measured = {};  // on or just above the floor (take-off, landing): taken as not moving
    own_accel_world_ = {};
    have_flow_velocity_ = false;
  } else {
    own_accel_world_ = {};  // no flow: no reference for the own acceleration
    have_flow_velocity_ = false;
    return;
  }
  float k = params_.flow_vel_gain * s.dt_s;
  if (k > 1.0f) k = 1.0f;
  state_.velocity_mps.x += k * (measured.x - state_.velocity_mps.x);
  state_.velocity_mps.y += k * (measured.y - state_.velocity_mps.y);
  last_flow_us_ = now_us;
  have_flow_ = true;
}

}  // namespace fc::estimation
