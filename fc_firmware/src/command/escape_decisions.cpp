#include "fc/command/escape_decisions.hpp"

namespace fc::command {

using protocols::EscapeDecision;

void EscapeDecisionLog::record(const ReceivedEscape* received, size_t count, EscapeDecision gate,
                               const EscapeDemand& demand, bool escaping, hal::TimeUs now_us) {
  bool accepted_now = false;
  for (size_t i = 0; i < count; ++i) {
    const ReceivedEscape& r = received[i];
    EscapeDecision d = r.link_decision;
    const bool link_rejected = d != EscapeDecision::accepted && d != EscapeDecision::ignored_other_direction;
    if (!link_rejected && gate != EscapeDecision::accepted) d = gate;
    if (d == EscapeDecision::accepted) accepted_now = true;
    add(r.seq, r.capture_time_us, r.command, d, r.received_us, r.arrival, true);
  }
  // The gate opened on a demand held from an earlier cycle (the refractory
  // time ended): that result is flown now.
  if (escaping && !was_escaping_ && !accepted_now && demand.active)
    add(demand.seq, demand.capture_time_us, demand.command, EscapeDecision::accepted, now_us, last_arrival_, false);
  was_escaping_ = escaping;
}

void EscapeDecisionLog::add(uint32_t seq, uint64_t capture_time_us, protocols::EscapeCommand command,
                            EscapeDecision decision, hal::TimeUs now_us, uint32_t arrival, bool has_arrival) {
  ++stats_.decisions;
  if (decision == EscapeDecision::accepted) ++stats_.accepted;
  if (has_arrival) last_arrival_ = arrival;
  if (count_ > 0) {
    EscapeDecisionEntry& last = entries_[(head_ + count_ - 1) % kEntries];
    if (has_arrival && arrival == last.last_arrival + 1u && last.command == command && last.decision == decision) {
      last.last_seq = seq;
      last.last_arrival = arrival;
      if (last.results < 0xFFFFFFFFu) ++last.results;
      last.sends = 0;  // changed: the ground station has not seen this yet
      return;
    }
  }
  if (count_ == kEntries) {
    if (entries_[head_].sends == 0) ++stats_.overwritten_unsent;
    head_ = (head_ + 1) % kEntries;
    --count_;
  }
  EscapeDecisionEntry& e = entries_[(head_ + count_) % kEntries];
  e = EscapeDecisionEntry{};
  e.index = next_index_++;
  e.command = command;
  e.decision = decision;
  e.first_seq = seq;
  e.last_seq = seq;
  e.capture_time_us = capture_time_us;
  e.results = 1;
  e.decided_us = now_us;
  e.last_arrival = arrival;
  ++count_;
  ++stats_.entries;
}

bool EscapeDecisionLog::next(EscapeDecisionEntry& out) {
  if (count_ == 0) return false;
  size_t best = 0;
  for (size_t i = 1; i < count_; ++i)
    if (entry(i).sends < entry(best).sends) best = i;
  EscapeDecisionEntry& e = entries_[(head_ + best) % kEntries];
  if (e.sends < 0xFF) ++e.sends;
  out = e;
  return true;
}

protocols::EscapeDecisionTelemetry EscapeDecisionLog::to_telemetry(const EscapeDecisionEntry& e, uint32_t now_ms) {
  protocols::EscapeDecisionTelemetry m;
  m.time_ms = now_ms;
  m.decision_index = e.index;
  m.command = e.command;
  m.decision = e.decision;
  m.first_seq = e.first_seq;
  m.last_seq = e.last_seq;
  m.capture_time_us = static_cast<uint32_t>(e.capture_time_us);
  m.results = protocols::saturate_u16(e.results);
  const uint64_t decided_ms = e.decided_us / 1000u;
  const uint64_t age_ms = now_ms > decided_ms ? now_ms - decided_ms : 0u;
  m.decided_age_ms = static_cast<uint16_t>(age_ms > 0xFFFFu ? 0xFFFFu : age_ms);
  return m;
}

}  // namespace fc::command
