#include "rig/links/byte_runs.hpp"

#include <algorithm>

namespace rig::links {

namespace {

TimeNs ceil_us(TimeNs t_ns) { return (t_ns + kNsPerUs - 1) / kNsPerUs; }

}  // namespace

uint32_t char_spacing_ns(const LineConfig& line) {
  const uint64_t bits = line.framing.bits_per_char();
  return static_cast<uint32_t>((bits * kNsPerSecond + line.baud / 2) / line.baud);
}

TimeNs sent_ns_of_run(const protocols::lockstep::ByteRun& run, const LineConfig& line) {
  const TimeNs first_complete_ns = run.first_us * kNsPerUs;
  const TimeNs char_ns = duration_ns(line.framing.bits_per_char(), line.baud);
  return first_complete_ns > char_ns ? first_complete_ns - char_ns : 0;
}

std::vector<protocols::lockstep::ByteRun> to_byte_runs(std::span<const Delivery> deliveries,
                                                       uint8_t usart, uint32_t spacing_ns) {
  std::vector<protocols::lockstep::ByteRun> runs;
  // The spacings that reproduce every byte of the current run: byte i at
  // first_us + k_i needs k_i * 1000 <= i * S < (k_i + 1) * 1000.
  uint64_t lo = 0, hi = UINT32_MAX;
  for (const Delivery& d : deliveries) {
    const TimeNs t_us = ceil_us(d.at_ns);
    // A flagged byte is a run of its own, so that its flags name it alone.
    if (!runs.empty() && d.line_flags == 0 && runs.back().line_flags == 0 &&
        runs.back().count < UINT16_MAX && t_us >= runs.back().first_us) {
      protocols::lockstep::ByteRun& run = runs.back();
      const uint64_t i = run.count;
      const uint64_t k = t_us - run.first_us;
      const uint64_t need_lo = std::max(lo, (k * kNsPerUs + i - 1) / i);
      const uint64_t need_hi = std::min(hi, ((k + 1) * kNsPerUs - 1) / i);
      if (need_lo <= need_hi) {
        lo = need_lo;
        hi = need_hi;
        // The link's own spacing when it fits (the usual case), else the nearest that does.
        run.spacing_ns = static_cast<uint32_t>(std::clamp<uint64_t>(spacing_ns, lo, hi));
        ++run.count;
        continue;
      }
    }
    protocols::lockstep::ByteRun run;
    run.usart = usart;
    run.count = 1;
    run.spacing_ns = spacing_ns;
    run.first_us = t_us;
    run.line_flags = d.line_flags;
    runs.push_back(run);
    lo = 0;
    hi = UINT32_MAX;
  }
  return runs;
}

}  // namespace rig::links
