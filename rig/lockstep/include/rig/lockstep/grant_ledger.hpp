#pragma once
// One firmware endpoint's side of the lockstep protocol, as plain logic: the
// grant sequence, a grant given ahead of its quantum and collected later, and
// the checks every Done must pass. The endpoint moves the bytes; this says
// what is allowed and, when not, why (protocols/lockstep.hpp).
#include <cstdint>
#include <string>

#include "protocols/lockstep.hpp"

namespace rig::lockstep {

using protocols::lockstep::TimeUs;

class GrantLedger {
 public:
  enum class State : uint8_t { idle, granted, granted_ahead };

  State state() const { return state_; }
  uint32_t sequence() const { return sequence_; }
  TimeUs granted_to_us() const { return end_us_; }

  // A grant to end_us: the next sequence number, or 0 with `error` if one is
  // still open (a Done has not closed it) or time would go backwards.
  uint32_t grant(TimeUs end_us, std::string& error);
  // The same, marked as given ahead of its quantum; refused when a grant
  // ahead is open already.
  uint32_t grant_ahead(TimeUs end_us, std::string& error);
  // The quantum (.., end_us] is now due: true when a grant ahead covers
  // exactly it (its Done is then awaited as for a plain grant).
  bool collect_ahead(TimeUs end_us, std::string& error);
  // Checks a Done against the open grant and closes it; false with `error`
  // for a Done of another sequence, one that overflowed, or none open.
  bool done(const protocols::lockstep::Done& d, std::string& error);
  // The endpoint failed or ended: nothing is open any more.
  void reset() { state_ = State::idle; awaiting_ = false; }
  bool awaiting_done() const { return awaiting_; }

 private:
  State state_ = State::idle;
  bool awaiting_ = false;
  uint32_t sequence_ = 0;
  TimeUs end_us_ = 0;
};

// A wall-clock bound over a clock the caller reads (milliseconds), so tests
// drive time by hand.
class Deadline {
 public:
  Deadline(uint64_t now_ms, uint32_t timeout_ms) : at_ms_(now_ms + timeout_ms) {}
  bool expired(uint64_t now_ms) const { return now_ms >= at_ms_; }
  // What is left, for poll(): 0 once expired.
  int remaining_ms(uint64_t now_ms) const {
    return now_ms >= at_ms_ ? 0 : static_cast<int>(at_ms_ - now_ms);
  }
  uint64_t at_ms() const { return at_ms_; }

 private:
  uint64_t at_ms_;
};

}  // namespace rig::lockstep
