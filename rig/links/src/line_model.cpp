#include "rig/links/line_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "protocols/lockstep.hpp"
#include "rig/links/baud_sampler.hpp"

namespace rig::links {

namespace {

// One random stream per fault kind (derive_seed(seed, stream)).
enum class Stream : uint64_t { duplicate = 1, garbage, burst, bit, drop, jitter, outage };

uint64_t stream_seed(uint64_t seed, Stream s) { return derive_seed(seed, static_cast<uint64_t>(s)); }

std::string describe(const std::vector<ConfigError>& errors) {
  std::string text = "invalid link configuration:";
  for (const ConfigError& e : errors) text += " " + e.field + ": " + e.message + ";";
  return text;
}

}  // namespace

std::vector<ConfigError> validate(const LineConfig& line, const std::string& prefix) {
  std::vector<ConfigError> errors;
  if (line.baud < 50 || line.baud > 20'000'000)
    errors.push_back({prefix + "baud", std::to_string(line.baud) + " is outside [50, 20000000]"});
  if (line.framing.data_bits < 5 || line.framing.data_bits > 8)
    errors.push_back({prefix + "framing.data_bits",
                      std::to_string(line.framing.data_bits) + " is outside [5, 8]"});
  if (line.framing.stop_bits < 1 || line.framing.stop_bits > 2)
    errors.push_back({prefix + "framing.stop_bits",
                      std::to_string(line.framing.stop_bits) + " is not 1 or 2"});
  return errors;
}

LineModel::LineModel(const LineConfig& line, const FaultConfig& faults, uint64_t seed)
    : line_(line),
      faults_(faults),
      duplicate_random_(stream_seed(seed, Stream::duplicate)),
      garbage_random_(stream_seed(seed, Stream::garbage)),
      burst_random_(stream_seed(seed, Stream::burst)),
      bit_random_(stream_seed(seed, Stream::bit)),
      drop_random_(stream_seed(seed, Stream::drop)),
      jitter_random_(stream_seed(seed, Stream::jitter)),
      outages_(faults, stream_seed(seed, Stream::outage)) {
  std::vector<ConfigError> errors = validate(line, "line.");
  for (ConfigError& e : validate(faults, "faults.")) errors.push_back(std::move(e));
  if (!errors.empty()) throw std::invalid_argument(describe(errors));
}

std::vector<LineModel::WireChar> LineModel::put_on_wire(std::span<const uint8_t> bytes,
                                                        FaultCounts& c) {
  const uint8_t mask = line_.framing.data_mask();
  std::vector<uint8_t> written(bytes.begin(), bytes.end());
  if (!written.empty() && duplicate_random_.chance(faults_.duplicate_rate)) {
    ++c.writes_duplicated;
    c.chars_duplicated += bytes.size();
    written.insert(written.end(), bytes.begin(), bytes.end());
  }
  std::vector<WireChar> wire;
  wire.reserve(written.size());
  for (uint8_t b : written) {
    if (garbage_random_.chance(faults_.garbage_rate)) {
      ++c.garbage_chars;
      wire.push_back({static_cast<uint8_t>(garbage_random_.below(256) & mask), true});
    }
    wire.push_back({static_cast<uint8_t>(b & mask), false});
  }
  c.chars_on_wire += wire.size();
  return wire;
}

void LineModel::corrupt(std::vector<WireChar>& wire, FaultCounts& c) {
  const uint8_t mask = line_.framing.data_mask();
  for (WireChar& ch : wire) {
    const uint8_t before = ch.value;
    if (burst_left_ == 0 && burst_random_.chance(faults_.burst_rate)) {
      ++c.bursts;
      burst_left_ = faults_.burst_length_bytes;
    }
    if (burst_left_ > 0) {
      --burst_left_;
      ++c.burst_chars;
      ch.value ^= static_cast<uint8_t>(1 + burst_random_.below(mask));  // non-zero, within mask
    }
    if (faults_.bit_error_rate > 0.0) {
      bool hit = false;
      for (unsigned bit = 0; bit < line_.framing.data_bits; ++bit) {
        if (!bit_random_.chance(faults_.bit_error_rate)) continue;
        ch.value ^= static_cast<uint8_t>(1u << bit);
        ++c.bits_flipped;
        hit = true;
      }
      if (hit) ++c.chars_bit_errored;
    }
    // Noise faults hit data bits only, after the sender computed parity.
    const uint8_t flipped = static_cast<uint8_t>(before ^ ch.value);
    if (flipped != 0) {
      ch.line_flags |= protocols::lockstep::kLineNoise;
      if (line_.framing.parity != Parity::none && (__builtin_popcount(flipped) & 1) != 0)
        ch.line_flags |= protocols::lockstep::kLineParityError;
    }
  }
}

LineModel::WireSlots LineModel::reserve_wire(TimeNs earliest_ns, size_t chars) {
  WireSlots slots;
  slots.end_ns.reserve(chars);
  if (!line_.pace_at_baud) {
    slots.first_start_ns = earliest_ns;
    slots.end_ns.assign(chars, earliest_ns);
    return slots;
  }
  const TimeNs wire_free_ns = burst_start_ns_ + duration_ns(burst_bits_, line_.baud);
  if (earliest_ns >= wire_free_ns) {  // the wire was idle: a new burst begins
    burst_start_ns_ = earliest_ns;
    burst_bits_ = 0;
  }
  slots.first_start_ns = burst_start_ns_ + duration_ns(burst_bits_, line_.baud);
  const unsigned bits = line_.framing.bits_per_char();
  for (size_t k = 0; k < chars; ++k) {
    burst_bits_ += bits;
    slots.end_ns.push_back(burst_start_ns_ + duration_ns(burst_bits_, line_.baud));
  }
  return slots;
}

std::vector<LineModel::Received> LineModel::sample_mismatched(TimeNs first_start_ns,
                                                              const std::vector<WireChar>& wire,
                                                              FaultCounts& c) {
  std::vector<uint8_t> bits;
  for (const WireChar& ch : wire) {
    const std::vector<uint8_t> char_bits = wire_bits(ch.value, line_.framing);
    bits.insert(bits.end(), char_bits.begin(), char_bits.end());
  }
  const double rx_bit = 1.0 / (1.0 + faults_.baud_mismatch_pct / 100.0);
  const std::vector<SampledChar> sampled = sample_waveform(bits, rx_bit, line_.framing);
  const double ns_per_bit = static_cast<double>(kNsPerSecond) / line_.baud;
  if (sampled.size() < wire.size()) c.chars_lost_by_mismatch += wire.size() - sampled.size();
  const double rx_char_bits = line_.framing.bits_per_char() / (1.0 + faults_.baud_mismatch_pct / 100.0);
  std::vector<Received> received;
  for (size_t i = 0; i < sampled.size(); ++i) {
    const SampledChar& s = sampled[i];
    if (i >= wire.size() || s.value != wire[i].value) ++c.chars_garbled_by_mismatch;
    const TimeNs end_ns =
        first_start_ns + static_cast<TimeNs>(std::ceil(s.end_bits * ns_per_bit));
    // The noise of the sender's character the receiver's start bit fell in.
    const double start_bits = std::max(0.0, s.end_bits - rx_char_bits);
    const auto under = static_cast<size_t>(start_bits / line_.framing.bits_per_char());
    uint8_t flags = under < wire.size() ? wire[under].line_flags : uint8_t{0};
    if (s.parity_error) flags |= protocols::lockstep::kLineParityError;
    if (s.framing_error) {
      ++c.framing_errors;
      flags |= protocols::lockstep::kLineFramingError;
      if (faults_.on_framing_error == FramingErrorAction::drop) continue;
      if (faults_.on_framing_error == FramingErrorAction::deliver_nul) {
        received.push_back({0, end_ns, flags});
        continue;
      }
    }
    received.push_back({s.value, end_ns, flags});
  }
  return received;
}

void LineModel::deliver(std::vector<Received>& received, TimeNs extra_ns, WriteRecord& record,
                        FaultCounts& c) {
  for (const Received& r : received) {
    if (drop_random_.chance(faults_.byte_drop_rate)) {
      ++c.chars_dropped;
      continue;
    }
    // A UART never reorders: a character is held behind the one before it.
    const TimeNs ordered = std::max(r.end_ns + line_.latency_ns + extra_ns, last_ordered_ns_);
    last_ordered_ns_ = ordered;
    TimeNs at = ordered;
    bool lost = false;
    bool held = false;
    while (const std::optional<OutageWindow> w = outages_.covering(at)) {
      if (w->kind == OutageKind::disconnect) {
        lost = true;
        break;
      }
      held = true;
      at = w->start_ns + w->duration_ns;
    }
    if (lost) {
      ++c.chars_lost_in_outage;
      continue;
    }
    c.chars_held_by_stall += held;
    if (taken_through_ns_ && at <= *taken_through_ns_) {
      // The receiver already had the window this was due in: deliver it in the
      // next one and count it, rather than lose it or deliver it in the past.
      ++c.chars_late;
      at = *taken_through_ns_ + 1;
    }
    at = std::max(at, last_delivery_ns_);
    last_delivery_ns_ = at;
    queue_.push_back({at, r.value, r.line_flags});
    record.delivered.push_back({at, r.value, r.line_flags});
    ++c.chars_delivered;
    if ((r.line_flags & protocols::lockstep::kLineNoise) != 0) ++c.noise_flags;
    if ((r.line_flags & protocols::lockstep::kLineParityError) != 0) ++c.parity_errors;
  }
}

WriteRecord LineModel::send(TimeNs sent_ns, std::span<const uint8_t> bytes) {
  WriteRecord record;
  record.sent_ns = sent_ns;
  record.sent.assign(bytes.begin(), bytes.end());
  FaultCounts& c = record.counts;
  ++c.writes;
  c.chars_sent += bytes.size();

  std::vector<WireChar> wire = put_on_wire(bytes, c);
  const WireSlots slots = reserve_wire(sent_ns, wire.size());
  corrupt(wire, c);

  std::vector<Received> received;
  if (faults_.baud_mismatch_pct != 0.0) {
    received = sample_mismatched(slots.first_start_ns, wire, c);
  } else {
    received.reserve(wire.size());
    for (size_t i = 0; i < wire.size(); ++i)
      received.push_back({wire[i].value, slots.end_ns[i], wire[i].line_flags});
  }

  TimeNs extra_ns = faults_.extra_latency_ns;
  if (faults_.jitter_max_ns > 0 && !wire.empty()) {
    const TimeNs jitter_ns = jitter_random_.below(faults_.jitter_max_ns + 1);
    if (jitter_ns > 0) ++c.writes_jittered;
    extra_ns += jitter_ns;
  }
  const uint64_t outages_before = outages_.windows_begun();
  deliver(received, extra_ns, record, c);
  c.outages += outages_.windows_begun() - outages_before;

  counts_ += c;
  return record;
}

std::vector<Delivery> LineModel::take_due(TimeNs t1_ns) {
  std::vector<Delivery> due;
  while (!queue_.empty() && queue_.front().at_ns <= t1_ns) {
    due.push_back(queue_.front());
    queue_.pop_front();
  }
  if (!taken_through_ns_ || t1_ns > *taken_through_ns_) taken_through_ns_ = t1_ns;
  return due;
}

size_t LineModel::count_due(TimeNs t1_ns) const {
  const auto first_later = std::upper_bound(
      queue_.begin(), queue_.end(), t1_ns,
      [](TimeNs t, const Delivery& d) { return t < d.at_ns; });
  return static_cast<size_t>(first_later - queue_.begin());
}

std::optional<TimeNs> LineModel::next_delivery_ns() const {
  if (queue_.empty()) return std::nullopt;
  return queue_.front().at_ns;
}

}  // namespace rig::links
