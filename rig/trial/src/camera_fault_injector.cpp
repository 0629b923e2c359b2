#include "rig/trial/camera_fault_injector.hpp"

#include <algorithm>
#include <cmath>

namespace rig::trial {

namespace {

enum : size_t { kDrop, kFrozen, kBlackout, kGain, kNoise, kJitter };

// splitmix64's finaliser: frame k's jitter from (seed, k), no state.
uint64_t mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

CameraFaultInjector::CameraFaultInjector(const scenario::CameraFaults& faults, uint64_t seed)
    : f_(faults),
      drop_rng_(seed),
      noise_rng_(seed ^ 0x5DEECE66Dull),
      jitter_seed_(mix(seed ^ 0x7A1D5EEDull)),
      tally_("camera.faults.",
             {
                 {"drop_rate", "camera_frames_dropped", f_.drop_rate > 0},
                 {"frozen_windows", "camera_frames_frozen", !f_.frozen_windows_s.empty()},
                 {"blackout_windows", "camera_frames_blacked_out", !f_.blackout_windows_s.empty()},
                 {"gain_steps", "camera_frames_gain_changed", !f_.gain_steps.empty()},
                 {"noise_sd", "camera_frames_noisy", f_.noise_sd > 0},
                 {"vsync_jitter_us", "camera_frames_jittered", f_.vsync_jitter_us > 0},
             }) {}

int64_t CameraFaultInjector::vsync_offset_us(uint64_t frame_index) const {
  if (f_.vsync_jitter_us == 0) return 0;
  const uint64_t span = 2ull * f_.vsync_jitter_us + 1;  // at most 1e6: the modulo bias is < 1e-13
  const uint64_t draw = mix(jitter_seed_ + 0x9E3779B97F4A7C15ull * (frame_index + 1)) % span;
  return static_cast<int64_t>(draw) - static_cast<int64_t>(f_.vsync_jitter_us);
}

bool CameraFaultInjector::apply(uint64_t vsync_us, cv::Mat& gray, int64_t vsync_offset_us) {
  const double t_s = window_seconds(vsync_us);
  if (vsync_offset_us != 0) tally_.strike(kJitter);  // a dropped frame's VSYNC moved too
  if (f_.drop_rate > 0) {
    std::bernoulli_distribution dropped(f_.drop_rate);
    if (dropped(drop_rng_)) {
      tally_.strike(kDrop);
      return false;
    }
  }
  if (in_windows(f_.frozen_windows_s, t_s) && !last_delivered_.empty()) {
    last_delivered_.copyTo(gray);  // the sensor repeats itself: nothing else changes it
    tally_.strike(kFrozen);
    return true;
  }
  if (in_windows(f_.blackout_windows_s, t_s)) {
    gray.setTo(0);
    tally_.strike(kBlackout);
  } else {
    double gain = 1.0;
    for (const auto& g : f_.gain_steps)
      if (t_s >= g.from_s) gain = g.gain;
    if (gain != 1.0) {
      gray.convertTo(gray, CV_8UC1, gain);  // saturates at 0 and 255
      tally_.strike(kGain);
    }
  }
  if (f_.noise_sd > 0) {
    std::normal_distribution<double> noise(0.0, f_.noise_sd);
    for (int r = 0; r < gray.rows; ++r) {
      uint8_t* row = gray.ptr<uint8_t>(r);
      for (int c = 0; c < gray.cols; ++c)
        row[c] = static_cast<uint8_t>(std::clamp(std::lround(row[c] + noise(noise_rng_)), 0L, 255L));
    }
    tally_.strike(kNoise);
  }
  gray.copyTo(last_delivered_);
  return true;
}

}  // namespace rig::trial
