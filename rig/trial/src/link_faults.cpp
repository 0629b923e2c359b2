#include "rig/trial/link_faults.hpp"

#include <cmath>

namespace rig::trial {

links::FaultConfig faults_from(const scenario::LinkFaults& f) {
  links::FaultConfig c;
  c.bit_error_rate = f.bit_error_rate;
  c.byte_drop_rate = f.byte_drop_rate;
  c.garbage_rate = f.garbage_rate;
  c.duplicate_rate = f.duplicate_rate;
  c.burst_rate = f.burst_rate;
  c.burst_length_bytes = f.burst_length_bytes;
  c.jitter_max_ns = static_cast<links::TimeNs>(std::llround(f.jitter_max_s * 1e9));
  c.baud_mismatch_pct = f.baud_mismatch_pct;
  auto windows = [&](const std::vector<std::array<double, 2>>& ws, links::OutageKind kind) {
    for (const auto& w : ws) {
      links::OutageWindow o;
      o.start_ns = static_cast<links::TimeNs>(std::llround(w[0] * 1e9));
      o.duration_ns = static_cast<links::TimeNs>(std::llround((w[1] - w[0]) * 1e9));
      o.kind = kind;
      c.outage_windows.push_back(o);
    }
  };
  windows(f.silent_windows_s, links::OutageKind::disconnect);
  windows(f.stall_windows_s, links::OutageKind::stall);
  return c;
}

std::vector<std::string> faults_not_applied(const scenario::LinkFaults& f, const links::FaultCounts& c,
                                            const std::string& prefix) {
  struct Check {
    const char* field;
    bool configured;
    uint64_t applied;  // the counts this field drives
  };
  const Check checks[] = {
      {"bit_error_rate", f.bit_error_rate > 0, c.bits_flipped},
      {"byte_drop_rate", f.byte_drop_rate > 0, c.chars_dropped},
      {"garbage_rate", f.garbage_rate > 0, c.garbage_chars},
      {"duplicate_rate", f.duplicate_rate > 0, c.writes_duplicated},
      {"burst_rate", f.burst_rate > 0, c.bursts},
      {"jitter_max_s", f.jitter_max_s > 0, c.writes_jittered},
      {"baud_mismatch_pct", f.baud_mismatch_pct != 0,
       c.framing_errors + c.chars_garbled_by_mismatch + c.chars_lost_by_mismatch},
      {"silent_windows", !f.silent_windows_s.empty(), c.chars_lost_in_outage},
      {"stall_windows", !f.stall_windows_s.empty(), c.chars_held_by_stall},
  };
  std::vector<std::string> out;
  for (const auto& k : checks)
    if (k.configured && k.applied == 0) out.push_back(prefix + k.field);
  return out;
}

}  // namespace rig::trial
