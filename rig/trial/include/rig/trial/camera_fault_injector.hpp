#pragma once
// Applies the detector camera's image faults (scenario camera.faults) to
// each rendered frame before it goes on the sensor: a dropped frame never
// reaches the DCMI port, a frozen one repeats the last delivered image, a
// blackout is all black, a gain step scales brightness, noise adds seeded
// white noise. Counts, per fault, the frames it changed, and names the
// configured faults that changed none.
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "rig/scenario/sensor_faults.hpp"

namespace rig::trial {

class CameraFaultInjector {
 public:
  CameraFaultInjector(const scenario::CameraFaults& faults, uint64_t seed);

  // Alters `gray` (CV_8UC1) for the frame whose VSYNC is at vsync_us; false:
  // the frame is dropped (not delivered).
  bool apply(uint64_t vsync_us, cv::Mat& gray);

  std::vector<std::pair<std::string, uint64_t>> counters() const;
  std::vector<std::string> not_applied() const;  // "camera.faults.noise_sd", ...

 private:
  struct Count {
    const char* field;
    const char* counter;
    bool configured;
    uint64_t n = 0;
  };
  scenario::CameraFaults f_;
  std::mt19937_64 drop_rng_, noise_rng_;
  cv::Mat last_delivered_;
  std::vector<Count> counts_;  // in the order: drop, frozen, blackout, gain, noise
};

}  // namespace rig::trial
