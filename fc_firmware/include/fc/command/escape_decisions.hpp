#pragma once
// The FC's own record of what it did with each escape command it received,
// for the telemetry's escape_decision message (protocols/telemetry.hpp), so
// that the ground station (and the rig's verdict) need not guess it from the
// flight mode.
//
// Each cycle, after the flight sequencer has run, record() gets the results
// the detector link kept that cycle (DetectorCommands::received()) and
// decides each one, in this order:
//   1. the link's rejection, if any (duplicate, stale seq, stale age,
//      inconsistent);
//   2. the sequencer's gate (FlightSequencer::escape_gate()): not flying,
//      failsafe, avoidance off, refractory;
//   3. ignored_other_direction when the demand keeps an earlier direction;
//   4. accepted.
// An escape that starts without a new result that cycle (the demand was held
// through the refractory time and the gate opened) is entered as accepted,
// for the result that holds the demand.
//
// Consecutive results (one right after the other on the link, with no
// result between them that asked for nothing) with the same command and
// decision make one entry (first and last seq, count); anything else starts
// the next one, with the next decision_index. So an entry is one stretch of
// the detector's command as the FC saw it, dated by its first decision. The last kEntries entries are kept; next() gives the
// one sent least often (the oldest of those), so every entry goes out again
// and again while the log is quiet and a lost radio packet costs nothing. An
// entry that grows counts as unsent again. An entry pushed out before it was
// ever sent is counted (overwritten_unsent) and shows at the ground station as
// a gap in decision_index.
#include <cstddef>
#include <cstdint>

#include "fc/command/detector_commands.hpp"
#include "hal/clock.hpp"
#include "protocols/telemetry.hpp"

namespace fc::command {

struct EscapeDecisionEntry {
  uint16_t index = 0;
  protocols::EscapeCommand command = protocols::EscapeCommand::none;
  protocols::EscapeDecision decision = protocols::EscapeDecision::accepted;
  uint32_t first_seq = 0;
  uint32_t last_seq = 0;
  uint64_t capture_time_us = 0;  // of first_seq
  uint32_t results = 0;
  hal::TimeUs decided_us = 0;    // FC time of the first result's decision
  uint32_t last_arrival = 0;     // ReceivedEscape::arrival of the last result
  uint8_t sends = 0;             // times next() gave it since it last changed (saturating)
};

struct EscapeDecisionStats {
  uint32_t decisions = 0;           // results decided
  uint32_t entries = 0;             // entries opened
  uint32_t accepted = 0;            // results decided accepted
  uint32_t overwritten_unsent = 0;  // entries pushed out of the log before being sent once
};

class EscapeDecisionLog {
 public:
  static constexpr size_t kEntries = 16;

  // received/count: this cycle's results (DetectorCommands::received());
  // gate: FlightSequencer::escape_gate() of this cycle's step; demand: the
  // demand that step saw; escaping: the step put the FC in escape mode.
  void record(const ReceivedEscape* received, size_t count, protocols::EscapeDecision gate,
              const EscapeDemand& demand, bool escaping, hal::TimeUs now_us);

  // The entry to send next, marked sent; false while the log is empty.
  bool next(EscapeDecisionEntry& out);
  // The telemetry message for an entry, sent at now_ms.
  static protocols::EscapeDecisionTelemetry to_telemetry(const EscapeDecisionEntry& e, uint32_t now_ms);

  size_t size() const { return count_; }
  // i = 0: the oldest entry kept.
  const EscapeDecisionEntry& entry(size_t i) const { return entries_[(head_ + i) % kEntries]; }
  const EscapeDecisionStats& stats() const { return stats_; }

 private:
  void add(uint32_t seq, uint64_t capture_time_us, protocols::EscapeCommand command,
           protocols::EscapeDecision decision, hal::TimeUs now_us, uint32_t arrival, bool has_arrival);

  EscapeDecisionEntry entries_[kEntries] = {};
  size_t head_ = 0;   // oldest
  size_t count_ = 0;
  uint16_t next_index_ = 0;
  bool was_escaping_ = false;
  uint32_t last_arrival_ = 0;  // of the last result recorded
  EscapeDecisionStats stats_{};
};

}  // namespace fc::command
