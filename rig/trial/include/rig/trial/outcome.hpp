#pragma once
// What happened in a trial, as the rig observed it (the facts a verdict is
// judged on). Filled by the trial loop; judged by verdict.hpp.
#include <string>
#include <utility>
#include <vector>

#include "protocols/detector_link.hpp"
#include "protocols/escape_command.hpp"
#include "protocols/telemetry.hpp"

namespace rig::trial {

struct EscapeEvent {
  double t_s = 0;          // simulated time the rig decoded the command's first frame
  protocols::EscapeCommand command = protocols::EscapeCommand::none;
  uint32_t detector_seq = 0;
  // What the FC reported it did with this command (its escape_decision
  // telemetry, protocols/telemetry.hpp), matched by detector seq: an entry
  // of the same command whose seq range overlaps this command's results
  // (detector_seq up to the detector's next command). reported is false
  // when no such report arrived: the FC never got the command, or its
  // report was lost on the radio ("unknown (no report received)").
  bool reported = false;
  // The FC flew it: a report says accepted. Judged against
  // pass.escape_allowed; only these count for pass.escape_required.
  bool acted = false;
  // accepted if any report says so, else the first report's reason.
  protocols::EscapeDecision fc_decision = protocols::EscapeDecision::accepted;
  uint32_t fc_decided_ms = 0;  // the FC's clock when it made that decision
};

// The text the verdict and the console give for an escape's decision.
inline const char* fc_decision_text(const EscapeEvent& e) {
  return e.reported ? protocols::to_string(e.fc_decision) : "unknown (no report received)";
}

struct CollisionEvent {
  double t_s = 0;
  std::string with;        // obstacle/intruder name, or "floor (hard landing)"
};

// What ran one firmware: "host" (a host build as a process) or "board" (a
// board image in the STM32F407 emulator, with its file and SHA-256).
struct FirmwareRun {
  std::string name;
  std::string kind;
  std::string image;         // board: the .elf; host: the executable
  std::string image_sha256;  // board only
  // A board detector: the C-LGMD's compute cycles per frame on the M4, as
  // the image counts them (DWT CYCCNT around the model's step; one emulated
  // cycle per instruction, so a lower bound of the chip's).
  bool has_compute_cycles = false;
  uint32_t frames_processed = 0;
  double compute_cycles_mean = 0;
  uint32_t compute_cycles_max = 0;
  // A board image: what its emulated core did (rig::board::EmulationStats,
  // over every power-on): instructions, cycles at the clock the image set
  // up and the share of them asleep in WFI, the powered simulated time, the
  // stack's high-water mark (painted at reset) and size.
  bool has_emulation = false;
  uint64_t instructions = 0, cycles = 0, sleep_cycles = 0, poll_skipped_cycles = 0;
  double powered_s = 0;
  uint32_t core_hz = 0;
  uint32_t stack_high_water_bytes = 0, stack_bytes = 0;
  double per_powered_s(uint64_t count) const { return powered_s > 0 ? static_cast<double>(count) / powered_s : 0.0; }
  double share_of_cycles(uint64_t count) const {
    return cycles > 0 ? static_cast<double>(count) / static_cast<double>(cycles) : 0.0;
  }
  double awake_fraction() const { return share_of_cycles(cycles - sleep_cycles); }
};

// One process fault of the scenario (processes.*) and what came of it.
struct ProcessFaultRecord {
  std::string firmware;     // "fc" or "detector"
  std::string fault;        // crash, hang, reboot
  double at_s = 0;          // as scheduled
  double applied_s = -1;    // the boundary it struck at; < 0: never
  double restarted_s = -1;  // reboot: when the firmware started again; < 0: not (yet)
  std::string what;         // what happened, in words (deterministic: no pids, no wall times)
};

// The FC's flight mode as its status telemetry reported it, when it changed
// (the rig's time of the report).
struct ModeChange {
  double t_s = 0;
  protocols::FlightMode mode = protocols::FlightMode::disarmed;
};

// lgmd.params: one upload of the parameter set, at the trial's start or
// after the detector was seen to reboot (param_upload.hpp).
struct ParamUploadAttempt {
  std::string reason;         // "start", or "detector reboot"
  uint32_t seq = 0;           // each upload its own, so an ack answers exactly one
  // A reboot: when the detector's heartbeat said it had restarted (arrival
  // time), and when it booted by its own account (arrival - uptime_us).
  double reboot_seen_t_s = -1;
  double detector_boot_t_s = -1;
  double first_sent_t_s = -1;  // < 0: not sent yet
  uint32_t attempts = 0;
  bool gave_up = false;        // every attempt sent and the last one's retry time passed, no ack
  bool acked = false;
  double acked_t_s = 0;
  protocols::LgmdParamAck ack{};
  std::string field;           // the rejected field's name ("none" when accepted)

  bool accepted(uint16_t sent_crc) const {
    return acked && ack.result == protocols::ParamAckResult::accepted && ack.params_crc == sent_crc &&
           ack.applied_seq == seq;
  }
  // A reboot's upload, acknowledged: how long the detector flew its
  // compiled-in parameters (boot to ack); < 0 otherwise.
  double without_set_s() const { return acked && detector_boot_t_s >= 0 ? acked_t_s - detector_boot_t_s : -1; }
};

struct ParamUploadRecord {
  bool requested = false;
  std::string source;         // the parameter file, or "inline in FILE:LINE"
  uint16_t sent_crc = 0;
  uint32_t retry_ms = 0;      // between attempts
  // The parameters sent, name -> value as text (the acknowledged set when
  // accepted with a matching CRC).
  std::vector<std::pair<std::string, std::string>> parameters;
  std::vector<ParamUploadAttempt> uploads;  // the first at t = 0, one more per detector reboot seen

  // The upload under way or last made (uploads is never empty once requested).
  const ParamUploadAttempt& last() const { return uploads.back(); }
  // Every upload that had its chance was accepted; one still within its
  // retries when the trial ended is not held against it (it is in the verdict).
  bool accepted() const;
  // Empty when accepted; otherwise why not (the first upload that failed), for the verdict.
  std::string failure() const;
};

// A --realtime trial: how well the world kept to the wall clock
// (realtime_loop.hpp). Wall-clock facts: they differ from run to run.
struct RealtimeRecord {
  bool on = false;               // false: a lockstep trial (deterministic)
  uint64_t max_behind_us = 0;    // the bound (--max-behind-ms)
  uint64_t steps = 0;            // world steps run
  uint64_t late_steps = 0;       // steps that started more than one step after their due time
  uint64_t worst_late_us = 0;    // the latest any step started
  uint64_t total_late_us = 0;    // lateness summed over the late steps
  std::string fell_behind;       // set when a step was later than the bound: which, and by how much
  // Bytes the link delivered with a line-status flag that a PTY or tty
  // cannot carry (a framing or parity error is dropped as the FC's USART
  // driver would drop it; noise is delivered): counted, not modelled.
  uint64_t line_flags_dropped = 0;
  uint64_t line_flags_noise_delivered = 0;
};

struct TrialOutcome {
  std::string scenario;
  uint64_t seed = 0;
  double sim_time_s = 0;
  double wall_time_s = 0;
  bool completed = false;             // ran to duration_s
  int interrupted_by_signal = 0;      // SIGINT/SIGTERM stopped it (the signal), or 0
  std::string firmware_failure;       // which firmware hung/crashed/exited, and how
  std::vector<FirmwareRun> firmwares;  // fc, then detector
  std::vector<CollisionEvent> collisions;
  double min_clearance_m = 1e9;
  std::string min_clearance_to;
  double min_clearance_t_s = 0;
  std::vector<EscapeEvent> escapes;
  // Link and bus health, as counts (name -> value) for the report.
  std::vector<std::pair<std::string, uint64_t>> counters;
  // Scenario fault fields that were set but struck nothing (e.g.
  // "links.radio.faults.silent_windows"): listed in verdict.json and printed.
  std::vector<std::string> faults_not_applied;
  std::vector<ProcessFaultRecord> process_faults;
  // The first frame or transfer a sensor_bus.faults outage (a bus-off
  // window, an I2C stuck window, a babbler that takes the whole bus) struck,
  // or < 0: none. pass.failsafe_within_s and mode_after_fault judge against
  // it as against a process fault.
  double bus_outage_s = -1;
  std::vector<ModeChange> fc_modes;
  double last_fc_status_t_s = -1;  // the last status report, or < 0: none
  ParamUploadRecord lgmd_params;       // requested == false: none sent
  RealtimeRecord realtime;
};

}  // namespace rig::trial
