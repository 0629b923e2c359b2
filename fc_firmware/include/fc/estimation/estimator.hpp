#pragma once
// The state estimate the controllers fly on, from the three sensors:
//   attitude      AttitudeFilter (gyro + accelerometer, referenced to the
//                 vehicle's own acceleration from the flow), every IMU sample
//   height, climb HeightFilter (accelerometer + ranger)
//   velocity      world-frame horizontal velocity: accelerometer-propagated,
//                 corrected toward the flow velocity (complementary, gain
//                 flow_vel_gain); near the floor (below flow_min_height_m)
//                 the vehicle is taken as standing still
//   position      horizontal flow odometry (integrated velocity) in the frame
//                 the vehicle booted in; z is the height
#include "fc/drivers/mpu6050.hpp"
#include "fc/drivers/px4flow.hpp"
#include "fc/drivers/srf02.hpp"
#include "fc/estimation/attitude_filter.hpp"
#include "fc/estimation/flow_velocity.hpp"
#include "fc/estimation/height_filter.hpp"
#include "fc/math/quat.hpp"
#include "fc/params.hpp"
#include "hal/clock.hpp"

namespace fc::estimation {

struct StateEstimate {
  math::Quat attitude;
  math::Vec3 rate_radps;        // body, gyro minus estimated bias
  math::Vec3 accel_world_mps2;  // world, gravity removed
  float height_m = 0.0f;
  float climb_rate_mps = 0.0f;
  math::Vec3 velocity_mps;      // world: x, y horizontal, z = climb rate
  math::Vec3 position_m;        // flow odometry x, y; z = height
};

class Estimator {
 public:
  explicit Estimator(const Params& p);

  void reset(const drivers::ImuSample& still_sample);
  void on_imu(const drivers::ImuSample& s, float dt_s);
  void on_range(const drivers::RangeSample& s);
  void on_flow(const drivers::FlowSample& s, hal::TimeUs now_us);

  const StateEstimate& state() const { return state_; }
  hal::TimeUs last_range_us() const { return last_range_us_; }
  hal::TimeUs last_flow_us() const { return last_flow_us_; }
  const FlowVelocity& last_flow() const { return last_flow_; }
  bool have_range() const { return have_range_; }
  // Ranger readings ignored by the innovation gate (Params::ranger_gate_m).
  uint32_t ranger_rejected() const { return ranger_rejected_; }
  bool have_flow() const { return have_flow_; }

 private:
  Params params_;
  AttitudeFilter attitude_;
  HeightFilter height_;
  StateEstimate state_{};
  FlowVelocity last_flow_{};
  hal::TimeUs last_range_us_ = 0;
  hal::TimeUs last_flow_us_ = 0;
  bool have_range_ = false;
  bool gated_ = false;              // readings have been outside the gate since gated_since_us_
  hal::TimeUs gated_since_us_ = 0;
  uint32_t ranger_rejected_ = 0;
  bool have_flow_ = false;
  // the vehicle's horizontal acceleration from successive flow velocities,
  // low-passed: the attitude filter's reference (AttitudeFilter)
  math::Vec3 own_accel_world_{};
  math::Vec3 last_flow_world_{};
  bool have_flow_velocity_ = false;
};

}  // namespace fc::estimation
