#include "fc/command/detector_commands.hpp"

namespace fc::command {

using protocols::EscapeCommand;

void DetectorCommands::poll(hal::Uart& uart, hal::TimeUs now_us) {
  uint8_t buf[64];
  for (;;) {
    const size_t n = uart.read(buf, sizeof buf);
    if (n == 0) break;
    feed(buf, n, now_us);
  }
  const hal::UartStats u = uart.stats();
  stats_.rx_overruns = u.rx_overruns;
  stats_.uart_framing_errors = u.framing_errors;
  stats_.uart_noise_errors = u.noise_errors;
  stats_.uart_parity_errors = u.parity_errors;
}

void DetectorCommands::feed(const uint8_t* data, size_t n, hal::TimeUs now_us) {
  using Event = protocols::DetectorLinkDecoder::Event;
  if (n > 0) last_byte_us_ = now_us;
  auto handle = [&](Event e) {
    if (e == Event::lgmd_result) on_result(decoder_.lgmd_result(), now_us);
    else if (e == Event::heartbeat) detector_status_ = decoder_.heartbeat().status;
  };
  for (size_t i = 0; i < n; ++i) {
    handle(decoder_.push(data[i]));
    for (Event e = decoder_.poll(); e != Event::none; e = decoder_.poll()) handle(e);
  }
}

void DetectorCommands::keep(const protocols::LgmdResult& r, protocols::EscapeDecision d, hal::TimeUs now_us) {
  if (r.escape == EscapeCommand::none && !r.collision) return;  // no escape asked for
  if (received_count_ >= kMaxReceived) { ++stats_.received_overflows; return; }
  received_[received_count_++] = {r.seq, r.capture_time_us, r.escape, d, now_us, arrivals_ - 1u};
}

void DetectorCommands::on_result(const protocols::LgmdResult& r, hal::TimeUs now_us) {
  using protocols::EscapeDecision;
  ++arrivals_;
  if (have_last_) {
    const auto ahead = static_cast<int32_t>(r.seq - last_.seq);
    if (ahead == 0) { ++stats_.duplicates; keep(r, EscapeDecision::ignored_duplicate, now_us); return; }
    if (ahead < 0) { ++stats_.stale; keep(r, EscapeDecision::ignored_stale_seq, now_us); return; }
  }
  const int64_t offset = static_cast<int64_t>(now_us) - static_cast<int64_t>(r.capture_time_us);
  if (have_offset_ && offset - min_offset_us_ > static_cast<int64_t>(p_.frame_max_age_ms * 1000.0f)) {
    ++stats_.stale;
    keep(r, EscapeDecision::ignored_stale_age, now_us);
    return;
  }
  const bool wants_escape = r.escape != EscapeCommand::none;
  if (r.collision != wants_escape) { ++stats_.inconsistent; keep(r, EscapeDecision::ignored_inconsistent, now_us); return; }

  if (!have_offset_ || offset < min_offset_us_) min_offset_us_ = offset;
  have_offset_ = true;
  if (have_last_) stats_.sequence_gaps += r.seq - last_.seq - 1u;
  last_ = r;
  have_last_ = true;
  detector_status_ = r.status;
  ++stats_.accepted;
  last_accept_us_ = now_us;
  alive_ = true;

  if (!r.collision) return;
  // Algorithm 1's expected velocity: speed_0 along the command's direction.
  const protocols::EscapeDirection dir = protocols::body_direction(r.escape);
  math::Vec3 v{};
  v.y = p_.speed0_mps * static_cast<float>(dir.y);
  v.z = p_.speed0_mps * static_cast<float>(dir.z);
  if (demand_.active) {
    if (r.escape != demand_.command) ++stats_.direction_changes_ignored;
  } else {
    ++stats_.escapes_started;
    demand_.active = true;
    demand_.command = r.escape;
    demand_.body_velocity_mps = v;
  }
  const bool same_direction = r.escape == demand_.command;
  if (same_direction) {
    demand_.seq = r.seq;
    demand_.capture_time_us = r.capture_time_us;
  }
  keep(r, same_direction ? EscapeDecision::accepted : EscapeDecision::ignored_other_direction, now_us);
  hold_until_us_ = now_us + static_cast<hal::TimeUs>(p_.escape_min_hold_ms * 1000.0f);
}

void DetectorCommands::update(hal::TimeUs now_us) {
  // A frame cut off mid-way: nothing more came for longer than a frame takes.
  if (now_us - last_byte_us_ > kIdleAbortUs) decoder_.abort();
  if (demand_.active && now_us >= hold_until_us_) demand_ = EscapeDemand{};
  if (alive_ && now_us - last_accept_us_ > static_cast<hal::TimeUs>(p_.link_timeout_ms * 1000.0f)) {
    alive_ = false;
    ++stats_.link_timeouts;
  }
}

uint32_t DetectorCommands::crc_errors() const { return decoder_.stats().framing.bad_crc; }

uint32_t DetectorCommands::framing_errors() const {
  const auto s = decoder_.stats();
  return s.framing.bad_length + s.framing.bad_version + s.framing.unknown_id + s.framing.truncated +
         s.bad_field + stats_.duplicates + stats_.stale + stats_.inconsistent + stats_.uart_framing_errors +
         stats_.uart_parity_errors;
}

}  // namespace fc::command
