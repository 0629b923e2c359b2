#pragma once
// The trial's timeline: one CSV row per logging period (default 10 ms of
// simulated time) with the true state, the FC's estimate (from its latest
// telemetry), the motor outputs, the latest C-LGMD result on the detector
// link and the command in force. Numbers are printed with fixed precision so
// the same trial and seed give the same bytes.
#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace rig::trial {

struct TimelineRow {
  double t_s = 0;
  std::array<double, 3> pos_m{};          // true, world ENU
  std::array<double, 3> vel_mps{};        // true, world ENU
  std::array<double, 3> rpy_deg{};        // true roll, pitch, yaw
  std::array<double, 3> est_pos_m{};      // FC estimate (telemetry)
  std::array<double, 3> est_vel_mps{};    // FC estimate, body frame
  std::array<double, 3> est_rpy_deg{};    // FC estimate
  std::array<uint16_t, 4> motor_us{};     // ESC pulses
  float u = 0, d = 0, l = 0, r = 0, kappa = 0;  // latest detector result
  bool spike = false;
  bool collision = false;
  std::string command = "none";            // detector's escape command
  std::string fc_mode;                     // from telemetry
  double clearance_m = 0;                  // to the nearest obstacle/intruder
};

class TimelineWriter {
 public:
  explicit TimelineWriter(std::ostream& out);
  void write(const TimelineRow& row);

 private:
  std::ostream& out_;
};

// Rows kept in memory for the plots (downsampled by the caller if needed).
using Timeline = std::vector<TimelineRow>;

}  // namespace rig::trial
