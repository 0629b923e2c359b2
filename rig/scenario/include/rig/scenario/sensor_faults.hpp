#pragma once
// Faults at the sensors' physical faces (scenario field `sensors`): what the
// IMU, the optical-flow sensor and the ultrasonic ranger measure, not what
// their buses do. Everything is off by default. Windows are [from_s, to_s]
// of simulated time. docs/scenarios.md has the table with ranges.
#include <array>
#include <vector>

#include "rig/scenario/yaml_fields.hpp"

namespace rig::scenario {

using Windows = std::vector<std::array<double, 2>>;

// Reads `key: [{from_s, to_s}, ...]` (to_s after from_s, both within 1e6 s).
Windows read_windows(Fields& f, const std::string& key);

struct ImuFaults {
  std::array<double, 3> accel_bias_mps2{};   // added to every sample from bias_from_s on
  std::array<double, 3> gyro_bias_radps{};
  double bias_from_s = 0.0;
  double accel_noise_sd_mps2 = -1.0;          // < 0: the part's own noise (PS 6.2)
  double gyro_noise_sd_radps = -1.0;
  Windows stuck_windows_s;                    // the sample registers stop updating
  Windows dropout_windows_s;                  // the chip does not answer (address NACK)
  double saturation_mps2 = 0.0;               // 0: none; else |specific force| per axis clips here
  double saturation_radps = 0.0;              // 0: none; else |rate| per axis clips here
  bool any() const;
};

struct QualityWindow {
  double from_s = 0.0, to_s = 0.0;
  double quality = 0.0;  // the floor's texture quality seen in the window, 0..1 (0: no flow)
};

struct FlowFaults {
  std::vector<QualityWindow> quality_drop_windows;
  Windows stuck_windows_s;  // the same frame forever (frozen data)
  bool any() const;
};

struct RangerFaults {
  Windows dropout_windows_s;    // no echo: the ranging reads 0 (beyond range)
  double spike_rate_hz = 0.0;   // false echoes started per simulated second
  double spike_range_m = 0.3;   // the false echo's range; each lasts one ranging (65 ms)
  bool any() const;
};

struct SensorFaults {
  ImuFaults imu;
  FlowFaults flow;
  RangerFaults ranger;
};

// Reads `sensors: {imu: {...}, flow: {...}, ranger: {...}}` with range checks.
SensorFaults read_sensor_faults(Fields& f);

// The detector camera's image faults (scenario field camera.faults), applied
// to each rendered frame before it goes on the sensor.
struct GainStep {
  double from_s = 0.0;
  double gain = 1.0;  // brightness factor from from_s on (an exposure or gain step)
};

struct CameraFaults {
  double drop_rate = 0.0;      // frames lost before the DCMI port, per frame (seeded)
  Windows frozen_windows_s;    // the last frame delivered again (a hung sensor pipeline)
  Windows blackout_windows_s;  // all black (lens covered, sensor in reset)
  std::vector<GainStep> gain_steps;
  double noise_sd = 0.0;       // white noise per pixel, grey levels (seeded)
  // Each frame's VSYNC (its capture time) moves from the nominal schedule by
  // an offset drawn uniformly from the integers [-vsync_jitter_us, +vsync_jitter_us],
  // independently per frame (seeded; the mean rate stays the sensor's). Below
  // half a frame period, so frames never change order. Unit: us.
  uint32_t vsync_jitter_us = 0;
  bool any() const;
};

CameraFaults read_camera_faults(Fields& f);

}  // namespace rig::scenario
