#pragma once
// Applies the detector camera's image faults (scenario camera.faults) to
// each rendered frame before it goes on the sensor: a dropped frame never
// reaches the DCMI port, a frozen one repeats the last delivered image, a
// blackout is all black, a gain step scales brightness, noise adds seeded
// white noise; VSYNC jitter moves each frame's capture time off the nominal
// schedule (vsync_offset_us). Counts, per fault, the frames it changed, and
// names the configured faults that changed none.
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "rig/scenario/sensor_faults.hpp"
#include "rig/trial/fault_tally.hpp"

namespace rig::trial {

class CameraFaultInjector {
 public:
  CameraFaultInjector(const scenario::CameraFaults& faults, uint64_t seed);

  // Alters `gray` (CV_8UC1) for the frame whose VSYNC is at vsync_us; false:
  // the frame is dropped (not delivered). vsync_offset_us: how far its VSYNC
  // was moved (vsync_offset_us(k)), counted when not 0.
  bool apply(uint64_t vsync_us, cv::Mat& gray, int64_t vsync_offset_us = 0);

  // How far frame k's VSYNC (k = 0 for the first frame of the schedule) lies
  // from its nominal time: uniform over the integers [-J, +J] us, J =
  // vsync_jitter_us, a function of the seed and k alone (so asking twice
  // gives the same answer, and the other faults' draws do not move it).
  int64_t vsync_offset_us(uint64_t frame_index) const;

  const scenario::CameraFaults& faults() const { return f_; }
  std::vector<std::pair<std::string, uint64_t>> counters() const { return tally_.counters(); }
  std::vector<std::string> not_applied() const { return tally_.not_applied(); }  // "camera.faults.noise_sd", ...

 private:
  scenario::CameraFaults f_;
  std::mt19937_64 drop_rng_, noise_rng_;
  uint64_t jitter_seed_;
  cv::Mat last_delivered_;
  FaultTally tally_;  // in the order: drop, frozen, blackout, gain, noise, vsync jitter
};

}  // namespace rig::trial
