#include "rig/links/fault_config.hpp"

#include <cmath>
#include <sstream>

namespace rig::links {

namespace {

void check_range(std::vector<ConfigError>& errors, const std::string& field, double value,
                 double lo, double hi, bool open_ends) {
  const bool inside = open_ends ? (value > lo && value < hi) : (value >= lo && value <= hi);
  if (std::isfinite(value) && inside) return;
  std::ostringstream text;
  text << value << " is outside " << (open_ends ? "(" : "[") << lo << ", " << hi
       << (open_ends ? ")" : "]");
  errors.push_back({field, text.str()});
}

}  // namespace

std::vector<ConfigError> validate(const FaultConfig& f, const std::string& prefix) {
  std::vector<ConfigError> errors;
  check_range(errors, prefix + "bit_error_rate", f.bit_error_rate, 0.0, 0.5, false);
  check_range(errors, prefix + "byte_drop_rate", f.byte_drop_rate, 0.0, 1.0, false);
  check_range(errors, prefix + "garbage_rate", f.garbage_rate, 0.0, 1.0, false);
  check_range(errors, prefix + "burst_rate", f.burst_rate, 0.0, 1.0, false);
  if (f.burst_length_bytes < 1 || f.burst_length_bytes > 65536)
    errors.push_back({prefix + "burst_length_bytes",
                      std::to_string(f.burst_length_bytes) + " is outside [1, 65536]"});
  check_range(errors, prefix + "duplicate_rate", f.duplicate_rate, 0.0, 1.0, false);
  check_range(errors, prefix + "outage_rate_hz", f.outage_rate_hz, 0.0, 1000.0, false);
  if (f.outage_rate_hz > 0.0 && f.outage_duration_ns == 0)
    errors.push_back({prefix + "outage_duration_ns", "must be > 0 when outage_rate_hz is > 0"});
  for (size_t i = 0; i < f.outage_windows.size(); ++i) {
    const OutageWindow& w = f.outage_windows[i];
    const std::string field = prefix + "outage_windows[" + std::to_string(i) + "]";
    if (w.duration_ns == 0) errors.push_back({field + ".duration_ns", "must be > 0"});
    if (w.start_ns + w.duration_ns < w.start_ns)
      errors.push_back({field + ".start_ns", "start + duration overflows the time range"});
  }
  check_range(errors, prefix + "baud_mismatch_pct", f.baud_mismatch_pct, -50.0, 50.0, true);
  return errors;
}

}  // namespace rig::links
