#pragma once
// The detector link, FC side: every byte from USART2 goes through the
// protocols::DetectorLinkDecoder (sync, length, version, id and CRC checked
// there, bad candidates dropped and counted). On top of that this module
// accepts an LgmdResult only if it is
//   - new: its sequence number is after the last accepted one (serial-number
//     arithmetic); the same number again is a duplicate, an earlier one stale;
//   - fresh: it did not arrive more than frame_max_age_ms later than the
//     freshest frames do. The two boards' clocks are not synchronised, so the
//     age is measured against the smallest (arrival - capture) offset seen:
//     that offset is the link's transport delay plus the clock offset;
//   - consistent: collision set iff an escape direction is given.
// Rejected results change nothing and are counted by reason.
//
// While a confirmed collision arrives (collision flag, escape direction) the
// demand is the expected body velocity of seed Algorithm 1: up/down -> z =
// +/-speed0, left/right -> y = +/-speed0, the other components 0. It is held
// for escape_min_hold_ms after the last confirming result, then released.
// An escape keeps the direction of the result that started it: later
// confirmations extend the hold but do not turn it (counted as
// direction_changes_ignored). Once the vehicle moves, its own motion shifts
// the whole image and Algorithm 1's least-excited subfield flickers between
// the others (seen in the rig: right, up, down, up in 0.2 s), which would
// make the vehicle dither instead of escape.
//
// Every received result that asks for an escape (a direction, or the
// collision flag) is also kept, with what these checks made of it, in
// received() until clear_received(): the flight controller turns them into
// the FC's escape decisions (escape_decisions.hpp) once the sequencer has
// run. Nothing here depends on that list.
//
// The link counts as alive while accepted results keep coming within
// link_timeout_ms (heartbeats alone do not carry detections, so they do not
// keep it alive). A partial frame left hanging for kIdleAbortUs is dropped
// and counted as truncated.
#include <cstdint>

#include "fc/math/vec3.hpp"
#include "fc/params.hpp"
#include "hal/clock.hpp"
#include "hal/uart.hpp"
#include "protocols/detector_link.hpp"
#include "protocols/telemetry.hpp"

namespace fc::command {

struct EscapeDemand {
  bool active = false;
  protocols::EscapeCommand command = protocols::EscapeCommand::none;
  math::Vec3 body_velocity_mps;  // body frame: x forward, y left, z up
  // The latest result in the demand's own direction (it holds the demand).
  uint32_t seq = 0;
  uint64_t capture_time_us = 0;
};

// A received result that asked for an escape and what the link's checks made
// of it: accepted into the demand in its direction, ignored_other_direction
// (accepted, but the demand keeps an earlier direction), or one of the
// link's rejections (ignored_duplicate, _stale_seq, _stale_age, _inconsistent).
struct ReceivedEscape {
  uint32_t seq = 0;
  uint64_t capture_time_us = 0;
  protocols::EscapeCommand command = protocols::EscapeCommand::none;
  protocols::EscapeDecision link_decision = protocols::EscapeDecision::accepted;
  hal::TimeUs received_us = 0;
  uint32_t arrival = 0;  // results decoded before it (any kind): consecutive ones differ by 1
};

struct CommandStats {
  uint32_t accepted = 0;
  uint32_t duplicates = 0;
  uint32_t stale = 0;
  uint32_t inconsistent = 0;
  uint32_t sequence_gaps = 0;   // results missing between two accepted ones (not an error of the frame)
  uint32_t escapes_started = 0;
  uint32_t direction_changes_ignored = 0;  // confirmations in another direction during an escape
  uint32_t link_timeouts = 0;   // times the link went silent
  uint32_t rx_overruns = 0;     // from the USART
  // Line-status errors the USART flagged (hal::UartStats): framing and parity
  // errors lose the byte, noise keeps it for the frame CRC to judge.
  uint32_t uart_framing_errors = 0;
  uint32_t uart_noise_errors = 0;
  uint32_t uart_parity_errors = 0;
  uint32_t received_overflows = 0;  // escape results not kept in received() (list full)
};

class DetectorCommands {
 public:
  static constexpr hal::TimeUs kIdleAbortUs = 10000;  // > one 51-byte frame (4.4 ms) + one loop period
  // At 11520 bytes/s a 2 ms cycle brings half a frame; 8 covers a burst a
  // delayed link releases at once.
  static constexpr size_t kMaxReceived = 8;

  explicit DetectorCommands(const Params& p) : p_(p) {}
  // The console's `param set` (on the ground): new limits, the link's state kept.
  void set_params(const Params& p) { p_ = p; }

  // Reads whatever the USART holds and decodes it.
  void poll(hal::Uart& uart, hal::TimeUs now_us);
  // Feeds bytes that arrived at now_us (poll() uses this; tests may too).
  void feed(const uint8_t* data, size_t n, hal::TimeUs now_us);
  void update(hal::TimeUs now_us);  // timeouts; call once per cycle after poll()

  const EscapeDemand& demand() const { return demand_; }
  bool link_alive() const { return alive_; }
  const CommandStats& stats() const { return stats_; }
  protocols::DetectorLinkStats link_stats() const { return decoder_.stats(); }
  const protocols::LgmdResult& last_result() const { return last_; }
  bool has_result() const { return have_last_; }
  uint16_t detector_status() const { return detector_status_; }
  // Errors of every kind, for telemetry: CRC, and everything else rejected.
  uint32_t crc_errors() const;
  uint32_t framing_errors() const;
  // The escape results received since the last clear_received(), in order.
  const ReceivedEscape* received() const { return received_; }
  size_t received_count() const { return received_count_; }
  void clear_received() { received_count_ = 0; }

 private:
  void on_result(const protocols::LgmdResult& r, hal::TimeUs now_us);
  void keep(const protocols::LgmdResult& r, protocols::EscapeDecision d, hal::TimeUs now_us);

  Params p_;
  protocols::DetectorLinkDecoder decoder_;
  CommandStats stats_{};
  EscapeDemand demand_{};
  protocols::LgmdResult last_{};
  bool have_last_ = false;
  bool alive_ = false;
  bool have_offset_ = false;
  int64_t min_offset_us_ = 0;
  hal::TimeUs last_accept_us_ = 0;
  hal::TimeUs last_byte_us_ = 0;
  hal::TimeUs hold_until_us_ = 0;
  uint16_t detector_status_ = 0;
  ReceivedEscape received_[kMaxReceived] = {};
  size_t received_count_ = 0;
  uint32_t arrivals_ = 0;  // results decoded so far
};

}  // namespace fc::command
