#include "rig/trial/sensor_fault_injector.hpp"

#include <algorithm>
#include <cmath>

namespace rig::trial {

namespace {

bool clip(double& v, double limit) {
  if (limit <= 0 || std::abs(v) <= limit) return false;
  v = std::copysign(limit, v);
  return true;
}

bool nonzero(const std::array<double, 3>& v) { return v[0] != 0 || v[1] != 0 || v[2] != 0; }

enum : size_t {
  kAccelBias,
  kGyroBias,
  kAccelNoise,
  kGyroNoise,
  kImuStuck,
  kImuDropout,
  kAccelSaturated,
  kGyroSaturated,
  kFlowQualityDrop,
  kFlowStuck,
  kRangerDropout,
  kRangerSpike,
};

}  // namespace

SensorFaultInjector::SensorFaultInjector(const scenario::SensorFaults& faults, uint64_t seed, uint64_t quantum_us)
    : f_(faults),
      quantum_us_(quantum_us),
      spike_rng_(seed),
      tally_("sensors.",
             {
                 {"imu.accel_bias_mps2", "sensor_imu_accel_bias_quanta", nonzero(f_.imu.accel_bias_mps2)},
                 {"imu.gyro_bias_radps", "sensor_imu_gyro_bias_quanta", nonzero(f_.imu.gyro_bias_radps)},
                 {"imu.accel_noise_sd_mps2", "sensor_imu_accel_noise_quanta", f_.imu.accel_noise_sd_mps2 >= 0},
                 {"imu.gyro_noise_sd_radps", "sensor_imu_gyro_noise_quanta", f_.imu.gyro_noise_sd_radps >= 0},
                 {"imu.stuck_windows", "sensor_imu_stuck_quanta", !f_.imu.stuck_windows_s.empty()},
                 {"imu.dropout_windows", "sensor_imu_dropout_quanta", !f_.imu.dropout_windows_s.empty()},
                 {"imu.saturation_mps2", "sensor_imu_accel_saturated_quanta", f_.imu.saturation_mps2 > 0},
                 {"imu.saturation_radps", "sensor_imu_gyro_saturated_quanta", f_.imu.saturation_radps > 0},
                 {"flow.quality_drop_windows", "sensor_flow_quality_drop_quanta", !f_.flow.quality_drop_windows.empty()},
                 {"flow.stuck_windows", "sensor_flow_stuck_quanta", !f_.flow.stuck_windows_s.empty()},
                 {"ranger.dropout_windows", "sensor_ranger_dropout_quanta", !f_.ranger.dropout_windows_s.empty()},
                 {"ranger.spike_rate_hz", "sensor_ranger_spikes", f_.ranger.spike_rate_hz > 0},
             }) {}

void SensorFaultInjector::apply(uint64_t now_us, SensorTruth& truth, emulators::mpu6050::Mpu6050Emulator& imu,
                                emulators::px4flow::Px4FlowEmulator& flow,
                                emulators::ranger::Srf02Emulator& ranger) {
  const double t_s = window_seconds(now_us);
  const auto& fi = f_.imu;

  // IMU: bias from bias_from_s on, noise all the run, windows, clipping.
  auto& noise = imu.noise();
  const bool biased = t_s >= fi.bias_from_s;
  const auto& ab = fi.accel_bias_mps2;
  const auto& gb = fi.gyro_bias_radps;
  noise.accel_bias_mps2 = biased ? emulators::mpu6050::Vector3{ab[0], ab[1], ab[2]} : imu_default_noise_.accel_bias_mps2;
  noise.gyro_bias_radps = biased ? emulators::mpu6050::Vector3{gb[0], gb[1], gb[2]} : imu_default_noise_.gyro_bias_radps;
  if (biased && nonzero(ab)) tally_.strike(kAccelBias);
  if (biased && nonzero(gb)) tally_.strike(kGyroBias);
  if (fi.accel_noise_sd_mps2 >= 0) {
    noise.accel_noise_sd_mps2 = fi.accel_noise_sd_mps2;
    tally_.strike(kAccelNoise);
  }
  if (fi.gyro_noise_sd_radps >= 0) {
    noise.gyro_noise_sd_radps = fi.gyro_noise_sd_radps;
    tally_.strike(kGyroNoise);
  }
  imu.faults().frozen_data = in_windows(fi.stuck_windows_s, t_s);
  if (imu.faults().frozen_data) tally_.strike(kImuStuck);
  imu.faults().no_answer = in_windows(fi.dropout_windows_s, t_s);
  if (imu.faults().no_answer) tally_.strike(kImuDropout);
  auto& a = truth.specific_force_mps2;
  auto& w = truth.angular_rate_radps;
  bool a_clipped = false, w_clipped = false;
  for (double* v : {&a.x, &a.y, &a.z}) a_clipped = clip(*v, fi.saturation_mps2) || a_clipped;
  for (double* v : {&w.x, &w.y, &w.z}) w_clipped = clip(*v, fi.saturation_radps) || w_clipped;
  if (a_clipped) tally_.strike(kAccelSaturated);
  if (w_clipped) tally_.strike(kGyroSaturated);

  // Flow: the floor's texture as the sensor sees it; a frozen frame.
  for (const auto& q : f_.flow.quality_drop_windows) {
    if (t_s >= q.from_s && t_s < q.to_s) {
      truth.flow.texture_quality = std::min(truth.flow.texture_quality, q.quality);
      tally_.strike(kFlowQualityDrop);
      break;
    }
  }
  flow.faults().frozen_data = in_windows(f_.flow.stuck_windows_s, t_s);
  if (flow.faults().frozen_data) tally_.strike(kFlowStuck);

  // Ranger: no echo in a dropout; a false echo held for one ranging.
  const auto& fr = f_.ranger;
  if (fr.spike_rate_hz > 0 && now_us >= spike_until_us_) {
    std::bernoulli_distribution starts(std::min(1.0, fr.spike_rate_hz * static_cast<double>(quantum_us_) * 1e-6));
    if (starts(spike_rng_)) {
      spike_until_us_ = now_us + ranger.params().ranging_time_us;
      tally_.strike(kRangerSpike);
    }
  }
  if (now_us < spike_until_us_) truth.range_m = fr.spike_range_m;
  if (in_windows(fr.dropout_windows_s, t_s)) {
    truth.range_m = ranger.params().max_range_m * 2.0;  // no echo comes back
    tally_.strike(kRangerDropout);
  }
}

}  // namespace rig::trial
