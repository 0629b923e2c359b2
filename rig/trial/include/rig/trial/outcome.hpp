#pragma once
// What happened in a trial, as the rig observed it (the facts a verdict is
// judged on). Filled by the trial loop; judged by verdict.hpp.
#include <string>
#include <vector>

#include "protocols/detector_link.hpp"
#include "protocols/escape_command.hpp"

namespace rig::trial {

struct EscapeEvent {
  double t_s = 0;          // simulated time the rig decoded the command's first frame
  protocols::EscapeCommand command = protocols::EscapeCommand::none;
  uint32_t detector_seq = 0;
  // The FC acted on it: within kEscapeActWindow_s after the command its
  // telemetry reported escape mode, flying this command (the FC keeps the
  // first direction of an escape, so later turns are listed, not flown). The FC ignores escapes outside its
  // flying phases (take-off, landing) and in its refractory time, so only
  // these are judged against pass.escape_allowed.
  bool acted = false;
};

inline constexpr double kEscapeActWindow_s = 0.5;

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
};

// lgmd.params: the parameter set sent to the detector and its ack
// (param_upload.hpp).
struct ParamUploadRecord {
  bool requested = false;
  std::string source;         // the parameter file, or "inline in FILE:LINE"
  uint32_t seq = 0;
  uint16_t sent_crc = 0;
  uint32_t attempts = 0;
  uint32_t retry_ms = 0;      // between attempts
  bool acked = false;
  double acked_t_s = 0;
  protocols::LgmdParamAck ack{};
  std::string field;          // the rejected field's name ("none" when accepted)
  // The parameters sent, name -> value as text (the acknowledged set when
  // accepted with a matching CRC).
  std::vector<std::pair<std::string, std::string>> parameters;

  bool accepted() const {
    return acked && ack.result == protocols::ParamAckResult::accepted && ack.params_crc == sent_crc &&
           ack.applied_seq == seq;
  }
  // Empty when accepted; otherwise why not, for the verdict.
  std::string failure() const;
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
  ParamUploadRecord lgmd_params;       // requested == false: none sent
};

}  // namespace rig::trial
