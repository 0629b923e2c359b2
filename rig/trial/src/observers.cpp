#include "rig/trial/observers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>

namespace rig::trial {

namespace {

Eigen::Vector3d rpy_deg(const Eigen::Quaterniond& q) {
  // ZYX (yaw, pitch, roll) of body -> world.
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -r(2, 0))));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw) * (180.0 / M_PI);
}

}  // namespace

void DetectorTap::push(const uint8_t* bytes, const protocols::lockstep::ByteRun& run,
                       std::vector<EscapeEvent>& escapes) {
  for (uint32_t i = 0; i < run.count; ++i) {
    auto ev = decoder_.push(bytes[i]);
    while (ev != protocols::DetectorLinkDecoder::Event::none) {
      if (ev == protocols::DetectorLinkDecoder::Event::lgmd_result) {
        latest_ = decoder_.lgmd_result();
        have_ = true;
        const auto cmd = latest_.collision ? latest_.escape : protocols::EscapeCommand::none;
        if (cmd != protocols::EscapeCommand::none && cmd != last_command_) {
          escapes.push_back(
              {static_cast<double>(protocols::lockstep::byte_time_us(run, i)) * 1e-6, cmd, latest_.seq});
        }
        last_command_ = cmd;
      }
      ev = decoder_.poll();
    }
  }
}

void ConsoleLog::push(const std::vector<uint8_t>& bytes, TimeUs t_us) {
  for (const uint8_t c : bytes) {
    if (c == '\n') {
      char stamp[32];
      std::snprintf(stamp, sizeof stamp, "%.6f ", static_cast<double>(t_us) * 1e-6);
      out_ << stamp << line_ << '\n';
      line_.clear();
    } else if (c != '\r') {
      line_ += static_cast<char>(c);
    }
  }
}

void ConsoleLog::finish() {
  if (!line_.empty()) out_ << "(unterminated) " << line_ << '\n';
  line_.clear();
}

void EscapeJudge::update(const FcEstimate& fc, TimeUs, std::vector<EscapeEvent>& escapes) {
  if (fc.escape_decision_reports == reports_seen_ && escapes.size() == escapes_seen_) return;
  reports_seen_ = fc.escape_decision_reports;
  escapes_seen_ = escapes.size();
  for (size_t i = 0; i < escapes.size(); ++i) {
    EscapeEvent& e = escapes[i];
    // The command's results: from its seq up to the next command's (serial
    // arithmetic relative to its first seq; the last one is open-ended).
    const bool last = i + 1 == escapes.size();
    const int64_t end = last ? INT64_MAX : static_cast<int32_t>(escapes[i + 1].detector_seq - e.detector_seq);
    e.reported = false;
    e.acted = false;
    for (const auto& [index, d] : fc.escape_decisions) {
      if (d.command != e.command) continue;
      int64_t lo = static_cast<int32_t>(d.first_seq - e.detector_seq);
      int64_t hi = static_cast<int32_t>(d.last_seq - e.detector_seq);
      if (lo > hi) std::swap(lo, hi);  // an entry of stale results can run backwards
      if (hi < 0 || lo >= end) continue;
      const uint32_t decided_ms = d.time_ms - d.decided_age_ms;
      if (!e.reported || (!e.acted && d.decision == protocols::EscapeDecision::accepted)) {
        e.fc_decision = d.decision;
        e.fc_decided_ms = decided_ms;
      }
      e.reported = true;
      if (d.decision == protocols::EscapeDecision::accepted) e.acted = true;
    }
  }
}

void TimelineRecorder::update(TimeUs t_us, const world::World& world, const FcEstimate& e,
                              const MotorHarness& motors, const DetectorTap& tap) {
  if (t_us < next_row_us_) return;
  next_row_us_ += period_us_;
  const world::TrueState s = world.true_state();
  TimelineRow row;
  row.t_s = static_cast<double>(t_us) * 1e-6;
  row.pos_m = {s.position_m.x(), s.position_m.y(), s.position_m.z()};
  row.vel_mps = {s.velocity_mps.x(), s.velocity_mps.y(), s.velocity_mps.z()};
  const Eigen::Vector3d rpy = rpy_deg(s.attitude);
  row.rpy_deg = {rpy.x(), rpy.y(), rpy.z()};
  row.est_pos_m = {e.position.x_mm * 1e-3, e.position.y_mm * 1e-3, e.position.z_mm * 1e-3};
  row.est_vel_mps = {e.position.vx_mmps * 1e-3, e.position.vy_mmps * 1e-3, e.position.vz_mmps * 1e-3};
  row.est_rpy_deg = {e.attitude.roll_cdeg * 0.01, e.attitude.pitch_cdeg * 0.01, e.attitude.yaw_cdeg * 0.01};
  row.fc_mode = e.have_status ? protocols::to_string(e.status.mode) : "";
  for (int ch = 0; ch < 4; ++ch) row.motor_us[static_cast<size_t>(ch)] = motors.pulse_us(ch);
  if (tap.have()) {
    const auto& r = tap.latest();
    row.u = r.u_potential;
    row.d = r.d_potential;
    row.l = r.l_potential;
    row.r = r.r_potential;
    row.kappa = r.kappa;
    row.spike = r.spike;
    row.collision = r.collision;
    row.command = protocols::to_string(r.collision ? r.escape : protocols::EscapeCommand::none);
  }
  row.clearance_m = world.clearance_m();
  writer_.write(row);
  rows_.push_back(row);
}

}  // namespace rig::trial
