#pragma once
// One direction of a USART link: a sender's writes are serialised at the
// baud rate (a write queues behind whatever is still on the wire), pass
// through the configured faults, and wait in a queue with their delivery
// times until the receiving side takes the ones due in its window.
//
// Timing: a character of a burst (characters back to back on the wire)
// ends at burst_start + ceil(bits_so_far * 1e9 / baud) ns, and is delivered
// at that end plus the link's latency (plus any injected latency and jitter).
// Nothing is ever delivered before its last stop bit has left the sender.
//
// The pipeline a write goes through, in this order (docs/links.md):
// duplicate -> garbage -> serialise -> bursts, bit errors -> receiver
// sampling (baud mismatch) -> drops -> latency, jitter -> outages -> queue.
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "rig/links/fault_config.hpp"
#include "rig/links/fault_counts.hpp"
#include "rig/links/outage_schedule.hpp"
#include "rig/links/random.hpp"
#include "rig/links/uart_framing.hpp"

namespace rig::links {

struct LineConfig {
  uint32_t baud = 115200;  // bit/s, [50, 20'000'000]
  UartFraming framing;     // 8N1 by default
  TimeNs latency_ns = 0;   // fixed delay from a character's end on the wire to its delivery
  // False when the sending end is a real board: its bytes already took their
  // wire time before the rig read them, so they are not serialised again.
  bool pace_at_baud = true;
};

std::vector<ConfigError> validate(const LineConfig& line, const std::string& prefix = "");

// What the receiving USART's status register shows with a character
// (protocols::lockstep::kLine* bits, RM0090 30.6.1), from the faults that hit
// it: framing error when its stop bit was sampled low (baud mismatch); noise
// when a bit error or a burst changed any of its data bits (a disturbance
// strong enough to flip a bit is taken to make the receiver's three samples
// of it disagree: an upper bound, as a real NF misses flips whose three
// samples agree); parity error when, with parity framing, the bits received
// do not match the parity bit.
struct Delivery {
  TimeNs at_ns = 0;
  uint8_t value = 0;
  uint8_t line_flags = 0;
  bool operator==(const Delivery&) const = default;
};

// What one write became: the per-link log line is made from it.
struct WriteRecord {
  TimeNs sent_ns = 0;
  std::vector<uint8_t> sent;
  std::vector<Delivery> delivered;  // in delivery order
  FaultCounts counts;               // this write's share of the direction's counts
};

class LineModel {
 public:
  // Throws std::invalid_argument naming every bad field.
  LineModel(const LineConfig& line, const FaultConfig& faults, uint64_t seed);

  // A write that left the sender's TX at sent_ns (or was written during the
  // quantum starting then).
  WriteRecord send(TimeNs sent_ns, std::span<const uint8_t> bytes);

  // Removes and returns every character due at or before t1_ns, in order:
  // called with the end of each receiver window (t0, t1] in turn.
  std::vector<Delivery> take_due(TimeNs t1_ns);
  // How many take_due(t1_ns) would return (for the lockstep grant).
  size_t count_due(TimeNs t1_ns) const;
  std::optional<TimeNs> next_delivery_ns() const;
  size_t queued() const { return queue_.size(); }

  const FaultCounts& counts() const { return counts_; }
  const LineConfig& line() const { return line_; }

 private:
  struct WireChar {
    uint8_t value;
    bool garbage;
    uint8_t line_flags = 0;  // set by corrupt()
  };
  struct Received {
    uint8_t value;
    TimeNs end_ns;
    uint8_t line_flags;
  };

  std::vector<WireChar> put_on_wire(std::span<const uint8_t> bytes, FaultCounts& c);
  void corrupt(std::vector<WireChar>& wire, FaultCounts& c);
  std::vector<Received> sample_mismatched(TimeNs first_start_ns, const std::vector<WireChar>& wire,
                                          FaultCounts& c);
  void deliver(std::vector<Received>& received, TimeNs extra_ns, WriteRecord& record, FaultCounts& c);
  struct WireSlots {
    TimeNs first_start_ns = 0;
    std::vector<TimeNs> end_ns;  // per character
  };
  WireSlots reserve_wire(TimeNs earliest_ns, size_t chars);

  LineConfig line_;
  FaultConfig faults_;
  Random duplicate_random_, garbage_random_, burst_random_, bit_random_, drop_random_,
      jitter_random_;
  OutageSchedule outages_;
  uint32_t burst_left_ = 0;

  TimeNs burst_start_ns_ = 0;  // the wire's current burst of back-to-back characters
  uint64_t burst_bits_ = 0;
  TimeNs last_ordered_ns_ = 0;   // latest delivery time before outages moved it
  TimeNs last_delivery_ns_ = 0;
  std::optional<TimeNs> taken_through_ns_;

  std::deque<Delivery> queue_;
  FaultCounts counts_;
};

}  // namespace rig::links
