#pragma once
// What can go wrong on one direction of a link: the struct a scenario fills
// (rig/trial maps the scenario's YAML onto it field by field). Every fault is
// off by default, so a default FaultConfig is a clean line. Every random
// choice is drawn from the link's seed, one independent stream per fault kind,
// so switching one kind on never changes where another kind strikes.
//
// This is the module's parameter table: each field below carries its unit,
// range and what it models (docs/links.md has the same as a table).
#include <cstdint>
#include <string>
#include <vector>

#include "rig/links/sim_time.hpp"

namespace rig::links {

// A disconnect loses what would have been delivered during the window (a
// cable pulled, a radio out of range); a stall holds it and delivers it all
// when the window ends (a stuck USB-serial adapter, a blocked driver).
enum class OutageKind : uint8_t { disconnect, stall };

struct OutageWindow {
  TimeNs start_ns = 0;     // simulated time the outage begins
  TimeNs duration_ns = 0;  // > 0
  OutageKind kind = OutageKind::disconnect;
};

// What the receiving end reads for a character whose stop bit was sampled
// low (only the baud mismatch makes these). Linux in raw mode without
// PARMRK/IGNPAR passes such a character as 0x00, hence the default.
enum class FramingErrorAction : uint8_t { deliver_nul, deliver_as_sampled, drop };

struct FaultConfig {
  // Probability that a data bit is inverted on the wire, independently per
  // bit. Unit: per bit. Range [0, 0.5]. Start, parity and stop bits are not hit.
  double bit_error_rate = 0.0;

  // Probability that a received character is lost (noise swallowed its start
  // bit; it still took its time on the wire). Unit: per character. Range [0, 1].
  double byte_drop_rate = 0.0;

  // Probability that a garbage character (uniform random value) appears on
  // the wire before a sent one, taking a character time. Unit: per sent
  // character. Range [0, 1].
  double garbage_rate = 0.0;

  // Probability that a burst of corruption starts at a character (checked
  // only outside a burst); each of the burst's characters is XORed with a
  // random non-zero mask. Unit: per character. Range [0, 1].
  double burst_rate = 0.0;
  // Characters each burst corrupts. Unit: characters. Range [1, 65536].
  uint32_t burst_length_bytes = 8;

  // Probability that a whole write (one send() call) goes on the wire twice,
  // back to back (a retransmitting modem, a USB-serial adapter replaying a
  // packet). Unit: per write. Range [0, 1].
  double duplicate_rate = 0.0;

  // Added to every delivery, on top of the link's latency. Unit: ns.
  TimeNs extra_latency_ns = 0;
  // Each write is delayed by a further uniform random [0, jitter_max_ns];
  // characters are never reordered (a later one is held behind an earlier
  // one). Unit: ns.
  TimeNs jitter_max_ns = 0;

  // Random outages: a Poisson process in simulated time, each lasting
  // outage_duration_ns, of outage_kind. Unit: per second of simulated time,
  // range [0, 1000]; duration in ns, > 0 when the rate is.
  double outage_rate_hz = 0.0;
  TimeNs outage_duration_ns = 0;
  OutageKind outage_kind = OutageKind::disconnect;
  // Scheduled outages, in any order, may overlap.
  std::vector<OutageWindow> outage_windows;

  // The receiver's baud relative to the link's, in percent (+2 = the
  // receiver's clock runs 2 % fast). Non-zero makes the receiver sample the
  // sender's waveform at its own bit time (rig/links/baud_sampler.hpp):
  // within about +-4 % 8N1 survives, beyond it come framing errors and
  // garbled characters. Unit: percent. Range (-50, 50).
  double baud_mismatch_pct = 0.0;
  FramingErrorAction on_framing_error = FramingErrorAction::deliver_nul;
};

// One problem with a config: the field's name as in this struct (prefixed
// by the caller's path, e.g. "faults.") and what is wrong with its value.
struct ConfigError {
  std::string field;
  std::string message;
};

// Every problem found (empty: the config is usable). `prefix` is put before
// each field name, so the caller can name the scenario's key.
std::vector<ConfigError> validate(const FaultConfig& faults, const std::string& prefix = "");

}  // namespace rig::links
