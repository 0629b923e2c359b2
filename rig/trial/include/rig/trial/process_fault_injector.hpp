#pragma once
// The scenario's process faults (processes: at_s, fc, detector,
// reboot_down_s) applied to the trial's two firmware endpoints at a quantum
// boundary: the first one at or after at_s, before anything is delivered
// for the next quantum and while no grant is open, so that what the
// firmware had done by then, and nothing after, is in the logs.
//
//   crash   the firmware ends at once (SIGKILL). It is left out of the
//           lockstep from then on; an FC's PWM timers stop with it (the
//           ESCs see no pulse and stop after their signal timeout).
//   hang    the firmware stops (SIGSTOP) and the next grant goes
//           unanswered: the rig's hang detector names it after the reply
//           bound (reply_timeout_ms of wall time), then it is left out. An
//           FC's timers go on with the last pulse widths (a CPU stuck in a
//           loop does not stop its timers).
//   reboot  the firmware is killed, off for reboot_down_s (an FC's PWM
//           stops), then started again with its clock at that time; it runs
//           its start-up and rejoins the lockstep and its links.
// A board image (rig/board) takes them as a board would: a power loss, a
// CPU stuck with interrupts masked (named at the next grant, without a wall
// clock wait), a power-on reset.
// Every fault is recorded (when it struck, what happened) and counted; one
// that never struck is named in faults_not_applied.
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rig/endpoint/firmware_endpoint.hpp"
#include "rig/endpoint/lockstep.hpp"
#include "rig/scenario/process_faults.hpp"
#include "rig/trial/motor_harness.hpp"
#include "rig/trial/outcome.hpp"

namespace rig::trial {

using protocols::lockstep::TimeUs;

class ProcessFaultInjector {
 public:
  static constexpr size_t kFc = 0, kDetector = 1;  // the loop's endpoint order

  explicit ProcessFaultInjector(const scenario::ProcessFaults& faults);
  // Told, just before endpoint k is started again after a reboot, so that
  // what the rig keeps per firmware (a sensor-bus server's transaction in
  // progress and last completed one) starts over as the firmware does.
  using RestartListener = std::function<void(size_t k)>;
  void set_restart_listener(RestartListener listener) { on_restart_ = std::move(listener); }

  // What is due at the boundary now_us; false with `error` when an endpoint
  // could not do it.
  bool apply_due(TimeUs now_us, const std::array<endpoint::FirmwareEndpoint*, 2>& endpoints,
                 endpoint::Lockstep& lockstep, MotorHarness& motors, std::string& error);
  // A fault of endpoint k strikes at or before t_us and has not yet: the
  // loop must not grant k a quantum beyond t_us ahead of its turn.
  bool pending_by(size_t k, TimeUs t_us) const;
  // Endpoint k's quantum to granted_to_us ended with `r`: true when that is
  // the injected hang being named (recorded; k is left out from now on).
  bool hang_detected(size_t k, const endpoint::QuantumResult& r, TimeUs granted_to_us, uint32_t reply_timeout_ms,
                     endpoint::Lockstep& lockstep);
  // Ended by a fault and not running again: nothing to shut down.
  bool gone(size_t k) const;
  // The simulated time the first fault struck, or < 0.
  double first_applied_s() const;

  const std::vector<ProcessFaultRecord>& records() const { return records_; }
  std::vector<std::pair<std::string, uint64_t>> counters() const;
  std::vector<std::string> not_applied() const;

 private:
  enum class Phase : uint8_t { idle, pending, stopped, off, gone, back };
  struct Slot {
    scenario::ProcessFaultKind kind = scenario::ProcessFaultKind::none;
    Phase phase = Phase::idle;
    TimeUs restart_at_us = 0;
    int record = -1;
  };
  void stop_motors(MotorHarness& motors) const;

  TimeUs at_us_ = 0;
  TimeUs down_us_ = 0;
  std::array<Slot, 2> slots_;
  std::vector<ProcessFaultRecord> records_;
  RestartListener on_restart_;
  uint64_t applied_ = 0, restarts_ = 0, hangs_named_ = 0;
};

}  // namespace rig::trial
