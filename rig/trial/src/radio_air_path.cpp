#include "rig/trial/radio_air_path.hpp"

#include <algorithm>

#include "rig/trial/link_faults.hpp"

namespace rig::trial {

namespace {

links::LineConfig air_line() {
  links::LineConfig l;
  // The payload's bytes arrive with the packet (its air time is the
  // emulator's): nothing to serialise, no fixed latency.
  l.pace_at_baud = false;
  l.latency_ns = 0;
  return l;
}

}  // namespace

RadioAirPath::RadioAirPath(const scenario::LinkFaults& faults, uint64_t seed)
    : line_(air_line(), faults_from(faults), seed) {}

bool RadioAirPath::carries(uint64_t /*start_us*/, uint64_t end_us, const std::vector<uint8_t>& payload) {
  ++attempts_;
  const links::TimeNs end_ns = links::ns_from_us(end_us);
  // Drop what earlier attempts delivered (each send's record says all this
  // needs); strictly before this end, so this attempt's bytes are not "late".
  line_.take_due(end_ns - 1);
  const links::WriteRecord w = line_.send(end_ns, payload);
  const links::TimeNs deadline_ns = end_ns + links::ns_from_us(kAckWaitUs);
  const size_t n = payload.size();
  bool intact = w.delivered.size() == n || (w.counts.writes_duplicated > 0 && w.delivered.size() == 2 * n);
  for (size_t i = 0; intact && i < w.delivered.size(); ++i)
    intact = w.delivered[i].value == payload[i % n] && w.delivered[i].at_ns <= deadline_ns;
  if (!intact) ++spoilt_;
  return intact;
}

}  // namespace rig::trial
