#pragma once
// The trial's loop on the wall clock (lgmd-rig run --realtime): the world
// steps when its step's end time has come on the wall clock, the firmwares
// run free on their own clocks (rig/endpoint free_running_endpoint.hpp),
// and the link model still times and faults every byte it relays, at the
// wall-clock time it was read. Between steps the loop waits in poll() on
// both firmwares, serving their sensor-bus requests, taking their USART
// bytes and motor outputs as they come, and writing the link's deliveries
// when they fall due.
//
// A step that starts after its due time is late by the difference; more than
// one physics step late counts in RealtimeStats. A step later than
// max_behind_us ends the trial: the flight did not happen in real time, so
// it is not judged (the verdict's reason says so). Not deterministic: the
// firmwares' and the rig's schedules are the host's.
#include <csignal>
#include <cstdint>
#include <string>

#include "protocols/detector_link.hpp"
#include "rig/endpoint/free_running_endpoint.hpp"
#include "rig/links/link.hpp"
#include "rig/trial/detector_bench.hpp"
#include "rig/trial/fc_bench.hpp"
#include "rig/trial/motor_harness.hpp"
#include "rig/trial/observers.hpp"
#include "rig/trial/outcome.hpp"
#include "rig/trial/param_upload.hpp"
#include "rig/trial/trial_outputs.hpp"
#include "rig/world/world.hpp"

namespace rig::trial {

struct RealtimeParts {
  world::World& world;
  MotorHarness& motors;
  links::Link& link;  // detector -> FC (a_to_b) and FC -> detector (b_to_a)
  const links::LineConfig& line;
  FcBench& fc_bench;
  DetectorBench& detector_bench;
  endpoint::FreeRunningEndpoint& fc;
  endpoint::FreeRunningEndpoint& detector;
  TrialOutputs& outputs;
  ParamUpload* params = nullptr;
};

struct RealtimeOptions {
  uint64_t duration_us = 0;
  uint32_t physics_step_us = 1000;
  uint32_t timeline_period_us = 10000;
  double stop_after_collision_s = 0.5;
  uint64_t max_behind_us = 100'000;
  // Wall time burnt in every step on top of the world's own (a slower
  // world: for checking the bound); 0 in real use.
  uint32_t step_load_us = 0;
};

class RealtimeLoop {
 public:
  RealtimeLoop(RealtimeParts parts, RealtimeOptions options, volatile sig_atomic_t* interrupt = nullptr);

  // Runs until the duration has passed, a collision's grace is over, a
  // firmware ends, the world falls behind (outcome.realtime.fell_behind) or
  // an interrupt arrives; false when it stopped on a failure
  // (outcome.firmware_failure or outcome.realtime.fell_behind says why).
  bool run(TrialOutcome& outcome);

  uint64_t now_us() const { return steps_ * opt_.physics_step_us; }
  bool reached_end() const { return now_us() >= opt_.duration_us; }
  ConsoleLog& console() { return console_; }
  const DetectorTap& detector_tap() const { return tap_; }
  const Timeline& timeline() const { return timeline_.rows(); }
  // Where the wall time went, seconds: stepping the world (render included), and the rest.
  double world_s() const { return world_s_; }

 private:
  bool step(TrialOutcome& o, std::string& error);
  bool relay(uint64_t wall_ns, TrialOutcome& o, std::string& error);
  void take(const endpoint::FreeRunOutput& fc, const endpoint::FreeRunOutput& det, uint64_t wall_ns,
            TrialOutcome& o);

  RealtimeParts p_;
  RealtimeOptions opt_;
  volatile sig_atomic_t* interrupt_;
  uint64_t steps_ = 0;
  uint64_t stop_us_ = 0;
  DetectorTap tap_;
  ConsoleLog console_;
  EscapeJudge escapes_;
  TimelineRecorder timeline_;
  size_t collisions_seen_ = 0;
  uint64_t status_reports_seen_ = 0;
  protocols::DetectorLinkDecoder ack_rx_;
  std::vector<uint8_t> console_bytes_;
  double world_s_ = 0;
  bool shm_unlinked_ = false;
};

}  // namespace rig::trial
