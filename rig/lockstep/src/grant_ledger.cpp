#include "rig/lockstep/grant_ledger.hpp"

namespace rig::lockstep {

namespace ls = protocols::lockstep;

uint32_t GrantLedger::grant(TimeUs end_us, std::string& error) {
  if (awaiting_) {
    error = "grant #" + std::to_string(sequence_) + " (to " + std::to_string(end_us_) +
            " us) is still open";
    return 0;
  }
  if (sequence_ > 0 && end_us <= end_us_) {
    error = "a grant to " + std::to_string(end_us) + " us does not move past the last one (" +
            std::to_string(end_us_) + " us)";
    return 0;
  }
  ++sequence_;
  end_us_ = end_us;
  state_ = State::granted;
  awaiting_ = true;
  return sequence_;
}

uint32_t GrantLedger::grant_ahead(TimeUs end_us, std::string& error) {
  if (state_ == State::granted_ahead) {
    error = "was granted ahead twice (to " + std::to_string(end_us_) + " and " + std::to_string(end_us) +
            " us)";
    return 0;
  }
  const uint32_t seq = grant(end_us, error);
  if (seq != 0) state_ = State::granted_ahead;
  return seq;
}

bool GrantLedger::collect_ahead(TimeUs end_us, std::string& error) {
  if (state_ != State::granted_ahead) {
    error = "has no grant ahead to collect for " + std::to_string(end_us) + " us";
    return false;
  }
  state_ = awaiting_ ? State::granted : State::idle;
  if (end_us == end_us_) return true;
  error = "was granted ahead to " + std::to_string(end_us_) + " us but run to " + std::to_string(end_us) +
          " us";
  return false;
}

bool GrantLedger::done(const ls::Done& d, std::string& error) {
  if (!awaiting_) {
    error = "sent Done #" + std::to_string(d.sequence) + " with no grant open";
    return false;
  }
  if (d.sequence != sequence_) {
    error = "answered grant #" + std::to_string(sequence_) + " with Done #" + std::to_string(d.sequence);
    return false;
  }
  constexpr uint8_t kOverflow = ls::kDoneTxOverflow | ls::kDonePinOverflow | ls::kDonePwmOverflow;
  if (d.flags & kOverflow) {
    error = "put out more in grant #" + std::to_string(sequence_) + " (to " + std::to_string(end_us_) +
            " us) than a Done carries (flags 0x" + std::to_string(d.flags) + ")";
    return false;
  }
  awaiting_ = false;
  if (state_ == State::granted) state_ = State::idle;  // a grant ahead stays to be collected
  return true;
}

}  // namespace rig::lockstep
