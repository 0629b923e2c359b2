#include "rig/trial/process_fault_injector.hpp"

#include <cmath>
#include <cstdio>

namespace rig::trial {

using scenario::ProcessFaultKind;

namespace {

const char* kNames[2] = {"fc", "detector"};

TimeUs us_of(double s) { return static_cast<TimeUs>(std::llround(s * 1e6)); }

std::string seconds(TimeUs t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", static_cast<double>(t) * 1e-6);
  return buf;
}

}  // namespace

ProcessFaultInjector::ProcessFaultInjector(const scenario::ProcessFaults& f)
    : at_us_(us_of(f.at_s)), down_us_(us_of(f.reboot_down_s)) {
  const ProcessFaultKind kinds[2] = {f.fc, f.detector};
  for (size_t k = 0; k < 2; ++k) {
    if (kinds[k] == ProcessFaultKind::none) continue;
    slots_[k].kind = kinds[k];
    slots_[k].phase = Phase::pending;
    slots_[k].record = static_cast<int>(records_.size());
    records_.push_back({kNames[k], scenario::to_string(kinds[k]), f.at_s, -1, -1, "never struck"});
  }
}

void ProcessFaultInjector::stop_motors(MotorHarness& motors) const {
  // No pulse at all: outside the ESC's valid range, so its signal-loss
  // failsafe stops the motor after its timeout (emulators/esc_motor).
  for (int ch = 0; ch < MotorHarness::kChannels; ++ch) motors.set_pulse_us(ch, 0.0);
}

bool ProcessFaultInjector::apply_due(TimeUs now_us, const std::array<endpoint::FirmwareEndpoint*, 2>& eps,
                                     endpoint::Lockstep& lockstep, MotorHarness& motors, std::string& error) {
  for (size_t k = 0; k < 2; ++k) {
    Slot& s = slots_[k];
    if (s.phase == Phase::pending && now_us >= at_us_) {
      ProcessFaultRecord& r = records_[static_cast<size_t>(s.record)];
      std::string how;
      switch (s.kind) {
        case ProcessFaultKind::crash:
          if (!eps[k]->crash(how, error)) return false;
          r.what = "crashed at " + seconds(now_us) + " (" + how + "); left out of the lockstep from then on";
          lockstep.set_active(k, false);
          if (k == kFc) stop_motors(motors);
          s.phase = Phase::gone;
          break;
        case ProcessFaultKind::hang:
          if (!eps[k]->stop_answering(error)) return false;
          r.what = "stopped at " + seconds(now_us) + "; the hang detector did not name it before the trial ended";
          s.phase = Phase::stopped;
          break;
        case ProcessFaultKind::reboot:
          if (!eps[k]->crash(how, error)) return false;
          r.what = "killed at " + seconds(now_us) + " for a reboot; not started again before the trial ended";
          lockstep.set_active(k, false);
          if (k == kFc) stop_motors(motors);
          s.phase = Phase::off;
          s.restart_at_us = now_us + down_us_;
          break;
        case ProcessFaultKind::none: break;
      }
      r.applied_s = static_cast<double>(now_us) * 1e-6;
      ++applied_;
    }
    if (s.phase == Phase::off && now_us >= s.restart_at_us) {
      ProcessFaultRecord& r = records_[static_cast<size_t>(s.record)];
      if (on_restart_) on_restart_(k);
      if (!eps[k]->restart(now_us, error)) {
        error = std::string("processes.") + kNames[k] + ": reboot: " + error;
        return false;
      }
      lockstep.set_active(k, true);
      r.restarted_s = static_cast<double>(now_us) * 1e-6;
      r.what = "killed at " + seconds(us_of(r.applied_s)) + " for a reboot, started again at " + seconds(now_us) +
               " (its clock from there) and said Hello";
      s.phase = Phase::back;
      ++restarts_;
    }
  }
  return true;
}

bool ProcessFaultInjector::pending_by(size_t k, TimeUs t_us) const {
  const Slot& s = slots_[k];
  return (s.phase == Phase::pending && at_us_ <= t_us) || (s.phase == Phase::off && s.restart_at_us <= t_us) ||
         s.phase == Phase::stopped;
}

bool ProcessFaultInjector::hang_detected(size_t k, const endpoint::QuantumResult& q, TimeUs granted_to_us,
                                         uint32_t reply_timeout_ms, endpoint::Lockstep& lockstep) {
  Slot& s = slots_[k];
  if (s.phase != Phase::stopped || q.outcome != endpoint::Outcome::hung) return false;
  ProcessFaultRecord& r = records_[static_cast<size_t>(s.record)];
  if (reply_timeout_ms > 0) {
    r.what = "stopped at " + seconds(us_of(r.applied_s)) + "; the rig's hang detector named it: no Done for the grant to " +
             seconds(granted_to_us) + " within " + std::to_string(reply_timeout_ms) +
             " ms of wall time; killed and left out of the lockstep from then on";
  } else {
    // An in-process endpoint (a board image) has no wall-clock wait: it
    // reports its stuck CPU at the first grant.
    r.what = "stopped at " + seconds(us_of(r.applied_s)) + "; the rig's hang detector named it: no Done for the grant to " +
             seconds(granted_to_us) + " (" + q.message + "); left out of the lockstep from then on";
  }
  lockstep.set_active(k, false);
  s.phase = Phase::gone;
  ++hangs_named_;
  return true;
}

bool ProcessFaultInjector::gone(size_t k) const {
  const Phase p = slots_[k].phase;
  return p == Phase::gone || p == Phase::off || p == Phase::stopped;
}

double ProcessFaultInjector::first_applied_s() const {
  double first = -1;
  for (const auto& r : records_)
    if (r.applied_s >= 0 && (first < 0 || r.applied_s < first)) first = r.applied_s;
  return first;
}

std::vector<std::pair<std::string, uint64_t>> ProcessFaultInjector::counters() const {
  if (records_.empty()) return {};
  return {{"process_faults_applied", applied_},
          {"process_hangs_named", hangs_named_},
          {"process_restarts", restarts_}};
}

std::vector<std::string> ProcessFaultInjector::not_applied() const {
  std::vector<std::string> out;
  for (size_t k = 0; k < 2; ++k) {
    const Slot& s = slots_[k];
    if (s.phase == Phase::pending) out.push_back(std::string("processes.") + kNames[k]);
    // Stopped but never named: the hang went undetected (the trial ended first).
    if (s.phase == Phase::stopped) out.push_back(std::string("processes.") + kNames[k] + " (hang not detected)");
    if (s.phase == Phase::off) out.push_back(std::string("processes.reboot_down_s (") + kNames[k] + " never restarted)");
  }
  return out;
}

}  // namespace rig::trial
