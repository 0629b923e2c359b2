#include "rig/scenario/sensor_faults.hpp"

namespace rig::scenario {

namespace {

constexpr double kLongest_s = 1e6;

}  // namespace

Windows read_windows(Fields& f, const std::string& key) {
  Windows out;
  for (auto& w : f.seq_of_maps(key)) {
    const double from = w.get_number("from_s", 0.0, kLongest_s);
    const double to = w.get_number("to_s", 0.0, kLongest_s);
    if (to <= from) w.error("to_s", "must be after from_s");
    out.push_back({from, to});
    w.finish();
  }
  return out;
}

bool ImuFaults::any() const {
  for (int i = 0; i < 3; ++i)
    if (accel_bias_mps2[i] != 0 || gyro_bias_radps[i] != 0) return true;
  return accel_noise_sd_mps2 >= 0 || gyro_noise_sd_radps >= 0 || !stuck_windows_s.empty() ||
         !dropout_windows_s.empty() || saturation_mps2 > 0 || saturation_radps > 0;
}

bool FlowFaults::any() const { return !quality_drop_windows.empty() || !stuck_windows_s.empty(); }

bool RangerFaults::any() const { return !dropout_windows_s.empty() || spike_rate_hz > 0; }

SensorFaults read_sensor_faults(Fields& f) {
  SensorFaults s;
  if (auto imu = f.opt_map("imu")) {
    ImuFaults& x = s.imu;
    // A biased accelerometer still reads within its +-16 g range; a gyro within +-2000 dps.
    if (auto b = imu->opt_vec3("accel_bias_mps2", -50.0, 50.0)) x.accel_bias_mps2 = *b;
    if (auto b = imu->opt_vec3("gyro_bias_radps", -10.0, 10.0)) x.gyro_bias_radps = *b;
    x.bias_from_s = imu->number_or("bias_from_s", 0.0, 0.0, kLongest_s);
    x.accel_noise_sd_mps2 = imu->number_or("accel_noise_sd_mps2", -1.0, 0.0, 20.0);
    x.gyro_noise_sd_radps = imu->number_or("gyro_noise_sd_radps", -1.0, 0.0, 5.0);
    x.stuck_windows_s = read_windows(*imu, "stuck_windows");
    x.dropout_windows_s = read_windows(*imu, "dropout_windows");
    x.saturation_mps2 = imu->number_or("saturation_mps2", 0.0, 0.0, 200.0);
    x.saturation_radps = imu->number_or("saturation_radps", 0.0, 0.0, 50.0);
    imu->finish();
  }
  if (auto flow = f.opt_map("flow")) {
    for (auto& w : flow->seq_of_maps("quality_drop_windows")) {
      QualityWindow q;
      q.from_s = w.get_number("from_s", 0.0, kLongest_s);
      q.to_s = w.get_number("to_s", 0.0, kLongest_s);
      q.quality = w.get_number("quality", 0.0, 1.0);
      if (q.to_s <= q.from_s) w.error("to_s", "must be after from_s");
      w.finish();
      s.flow.quality_drop_windows.push_back(q);
    }
    s.flow.stuck_windows_s = read_windows(*flow, "stuck_windows");
    flow->finish();
  }
  if (auto ranger = f.opt_map("ranger")) {
    s.ranger.dropout_windows_s = read_windows(*ranger, "dropout_windows");
    s.ranger.spike_rate_hz = ranger->number_or("spike_rate_hz", 0.0, 0.0, 100.0);
    s.ranger.spike_range_m = ranger->number_or("spike_range_m", 0.3, 0.0, 10.0);
    ranger->finish();
  }
  f.finish();
  return s;
}

bool CameraFaults::any() const {
  return drop_rate > 0 || !frozen_windows_s.empty() || !blackout_windows_s.empty() || !gain_steps.empty() ||
         noise_sd > 0 || vsync_jitter_us > 0;
}

CameraFaults read_camera_faults(Fields& f) {
  CameraFaults c;
  c.drop_rate = f.number_or("drop_rate", 0.0, 0.0, 1.0);
  c.frozen_windows_s = read_windows(f, "frozen_windows");
  c.blackout_windows_s = read_windows(f, "blackout_windows");
  double last_from = -1.0;
  for (auto& g : f.seq_of_maps("gain_steps")) {
    GainStep step;
    step.from_s = g.get_number("from_s", 0.0, kLongest_s);
    step.gain = g.get_number("gain", 0.0, 16.0);
    if (step.from_s <= last_from) g.error("from_s", "gain steps must be in increasing time");
    last_from = step.from_s;
    g.finish();
    c.gain_steps.push_back(step);
  }
  c.noise_sd = f.number_or("noise_sd", 0.0, 0.0, 128.0);
  c.vsync_jitter_us = static_cast<uint32_t>(f.integer_or("vsync_jitter_us", 0, 0, 499'999));
  f.finish();
  return c;
}

}  // namespace rig::scenario
