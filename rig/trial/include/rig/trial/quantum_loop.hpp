#pragma once
// The trial's loop over lockstep quanta (t, t + q] (docs/lockstep.md), read
// as its phases:
//   sense        the emulators' physical faces from the true state at t
//   camera       a frame whose VSYNC falls in the quantum, rendered at t
//   link_to_fc   the detector -> FC bytes the link model delivers by t + q
//   link_to_det  lgmd.params: the parameter set (sent, resent until acked,
//                uploaded again after a detector reboot)
//                and the FC -> detector bytes the link delivers by t + q
//   run_firmware both firmwares run the quantum at once (Lockstep)
//   take_outputs the detector's bytes into the link model, the FC's console,
//                its telemetry, the FC's decision on each escape
//   grant_ahead  the detector's next quantum, when it needs nothing new
//   step_world   physics to t + q, the FC's PWM changes at their steps
//   observe      collisions (they bring the stop forward), the timeline
// Process faults (processes.*) strike at the boundary before sense, while
// no grant is open (process_fault_injector.hpp).
// The loop knows its firmwares only as endpoints; a phase that fails names
// the reason in the outcome and ends the loop.
#include <csignal>
#include <string>

#include "rig/endpoint/firmware_endpoint.hpp"
#include "rig/endpoint/lockstep.hpp"
#include "rig/links/link.hpp"
#include "rig/lockstep/quantum_clock.hpp"
#include "rig/trial/detector_bench.hpp"
#include "rig/trial/fc_bench.hpp"
#include "rig/trial/motor_harness.hpp"
#include "rig/trial/observers.hpp"
#include "rig/trial/outcome.hpp"
#include "rig/trial/process_fault_injector.hpp"
#include "rig/trial/param_upload.hpp"
#include "rig/trial/trial_outputs.hpp"
#include "rig/world/world.hpp"

namespace rig::trial {

// Where the loop's wall time went, seconds.
struct LoopTiming {
  double physics_s = 0, render_s = 0, firmware_s = 0, other_s = 0;
};

struct TrialParts {
  world::World& world;
  MotorHarness& motors;
  links::Link& link;           // detector -> FC (a_to_b) and FC -> detector (b_to_a)
  const links::LineConfig& line;
  FcBench& fc_bench;
  DetectorBench& detector_bench;
  endpoint::FirmwareEndpoint& fc;
  endpoint::FirmwareEndpoint& detector;
  TrialOutputs& outputs;
  ProcessFaultInjector* process_faults = nullptr;  // the scenario's processes.*, if any
  ParamUpload* params = nullptr;  // lgmd.params, or none
};

class QuantumLoop {
 public:
  QuantumLoop(TrialParts parts, lockstep::QuantumClock clock, double stop_after_collision_s,
              TimeUs timeline_period_us, volatile sig_atomic_t* interrupt = nullptr);

  // Runs until the clock stops, a phase fails or an interrupt arrives
  // (outcome.interrupted_by_signal); false when a phase failed
  // (outcome.firmware_failure says why).
  bool run(TrialOutcome& outcome);

  const lockstep::QuantumClock& clock() const { return clock_; }
  const LoopTiming& timing() const { return timing_; }
  const DetectorTap& detector_tap() const { return tap_; }
  ConsoleLog& console() { return console_; }
  const Timeline& timeline() const { return timeline_.rows(); }

 private:
  bool sense_and_camera(const world::TrueState& state, std::string& error);
  bool link_to_fc(std::string& error);
  bool link_to_detector(std::string& error);
  bool run_firmware(std::vector<endpoint::QuantumResult>& results, std::string& error);
  void take_outputs(const std::vector<endpoint::QuantumResult>& results, TrialOutcome& o);
  bool grant_ahead(std::string& error);
  void step_world(const protocols::lockstep::Done& fc_done);
  void observe(TrialOutcome& o);
  void watch_mode(TrialOutcome& o);

  TrialParts p_;
  lockstep::QuantumClock clock_;
  double stop_after_collision_s_;
  endpoint::Lockstep lockstep_;
  DetectorTap tap_;
  ConsoleLog console_;
  EscapeJudge escapes_;
  TimelineRecorder timeline_;
  LoopTiming timing_;
  size_t collisions_seen_ = 0;
  uint64_t status_reports_seen_ = 0;
  protocols::DetectorLinkDecoder ack_rx_;  // lgmd.params: acks and heartbeats as the line delivers them to the FC
  volatile sig_atomic_t* interrupt_;
};

// The endpoint's failure message with the end of its stderr.
std::string describe_failure(endpoint::FirmwareEndpoint& fw, const endpoint::QuantumResult& q);

}  // namespace rig::trial
