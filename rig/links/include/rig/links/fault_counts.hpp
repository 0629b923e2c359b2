#pragma once
// What one direction of a link carried and what the faults did to it, each
// kind counted on its own. A ChunkRecord holds the same counts for one write.
#include <array>
#include <cstdint>
#include <string>

namespace rig::links {

struct FaultCounts {
  // Traffic.
  uint64_t writes = 0;             // send() calls
  uint64_t chars_sent = 0;         // characters handed in by the sender
  uint64_t chars_on_wire = 0;      // after duplication and garbage
  uint64_t chars_delivered = 0;    // handed to the receiver's queue
  // Faults.
  uint64_t bits_flipped = 0;
  uint64_t chars_bit_errored = 0;  // characters with at least one flipped bit
  uint64_t chars_dropped = 0;
  uint64_t garbage_chars = 0;
  uint64_t bursts = 0;
  uint64_t burst_chars = 0;        // characters corrupted by bursts
  uint64_t writes_duplicated = 0;
  uint64_t chars_duplicated = 0;
  uint64_t writes_jittered = 0;    // writes given a non-zero jitter delay
  uint64_t outages = 0;            // outage windows begun (up to the latest delivery time)
  uint64_t chars_lost_in_outage = 0;
  uint64_t chars_held_by_stall = 0;
  uint64_t framing_errors = 0;     // stop bit sampled low (baud mismatch)
  uint64_t chars_garbled_by_mismatch = 0;  // sampled value differs from the sent one
  uint64_t chars_lost_by_mismatch = 0;     // fewer characters sampled than sent
  uint64_t chars_late = 0;         // due before an already taken window: delivered late
  // Line status the receiver is told of (docs/links.md "Line-status flags").
  uint64_t noise_flags = 0;        // characters delivered with the noise flag
  uint64_t parity_errors = 0;      // characters delivered with a parity error

  FaultCounts& operator+=(const FaultCounts& other);
  FaultCounts operator-(const FaultCounts& other) const;
  bool operator==(const FaultCounts&) const = default;
};

// Names (as printed in the link log and counter reports) and members, in
// print order; the first kTrafficFields are traffic, the rest faults.
struct FaultCountField {
  const char* name;
  uint64_t FaultCounts::*member;
};
constexpr size_t kTrafficFields = 4;
extern const std::array<FaultCountField, 22> kFaultCountFields;

// "bits_flipped:3,chars_dropped:1", fault fields only, non-zero only; "-" when none.
std::string format_fault_list(const FaultCounts& counts);

}  // namespace rig::links
