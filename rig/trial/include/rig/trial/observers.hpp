#pragma once
// What the rig watches in a trial without taking part in it: each observer
// reads one stream and keeps one record.
//   DetectorTap      the detector's output as sent (before the link's
//                    faults): the latest C-LGMD result and the escape commands
//   ConsoleLog       the FC's console, one time-stamped line per line
//   EscapeJudge      what the FC decided about each escape command (its telemetry)
//   TimelineRecorder one timeline row per period (timeline.hpp)
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "protocols/detector_link.hpp"
#include "protocols/lockstep.hpp"
#include "rig/trial/fc_peripherals.hpp"
#include "rig/trial/motor_harness.hpp"
#include "rig/trial/outcome.hpp"
#include "rig/trial/timeline.hpp"
#include "rig/world/world.hpp"

namespace rig::trial {

using protocols::lockstep::TimeUs;

class DetectorTap {
 public:
  // Bytes of one run the detector put out; a new escape command is appended
  // to `escapes` at the time its frame's last byte left the detector.
  void push(const uint8_t* bytes, const protocols::lockstep::ByteRun& run, std::vector<EscapeEvent>& escapes);
  bool have() const { return have_; }
  const protocols::LgmdResult& latest() const { return latest_; }
  protocols::DetectorLinkStats stats() const { return decoder_.stats(); }

 private:
  protocols::DetectorLinkDecoder decoder_;
  protocols::LgmdResult latest_{};
  bool have_ = false;
  protocols::EscapeCommand last_command_ = protocols::EscapeCommand::none;
};

class ConsoleLog {
 public:
  explicit ConsoleLog(std::ostream& out) : out_(out) {}
  // Console bytes of the quantum ending at t_us: each complete line is
  // written stamped with that time.
  void push(const std::vector<uint8_t>& bytes, TimeUs t_us);
  // A last line without its newline is kept, marked.
  void finish();

 private:
  std::ostream& out_;
  std::string line_;
};

class EscapeJudge {
 public:
  // Each escape's decision from the FC's own reports (FcEstimate::
  // escape_decisions; see EscapeEvent). Re-judges every escape whenever a
  // new report has arrived, so the outcome is current whenever the loop stops.
  void update(const FcEstimate& fc, TimeUs t_us, std::vector<EscapeEvent>& escapes);

 private:
  uint64_t reports_seen_ = 0;
  size_t escapes_seen_ = 0;
};

class TimelineRecorder {
 public:
  TimelineRecorder(std::ostream& out, TimeUs period_us) : writer_(out), period_us_(period_us) {}
  // A row when t_us has reached the next period.
  void update(TimeUs t_us, const world::World& world, const FcEstimate& fc, const MotorHarness& motors,
              const DetectorTap& tap);
  const Timeline& rows() const { return rows_; }

 private:
  TimelineWriter writer_;
  TimeUs period_us_;
  TimeUs next_row_us_ = 0;
  Timeline rows_;
};

}  // namespace rig::trial
