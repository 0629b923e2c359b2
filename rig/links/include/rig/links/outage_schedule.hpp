#pragma once
// When one direction of a link is out: the scheduled windows of the fault
// config plus random ones (a Poisson process in simulated time from its own
// random stream, so the schedule never depends on the traffic). Queries must
// come in non-decreasing time, as a line's deliveries do.
#include <optional>
#include <vector>

#include "rig/links/fault_config.hpp"
#include "rig/links/random.hpp"

namespace rig::links {

class OutageSchedule {
 public:
  OutageSchedule(const FaultConfig& faults, uint64_t stream_seed);

  // The window that covers t_ns (start <= t < start + duration), if any.
  std::optional<OutageWindow> covering(TimeNs t_ns);
  // Windows begun at or before the latest queried time.
  uint64_t windows_begun() const { return begun_; }

 private:
  void advance_random(TimeNs t_ns);
  void count_begun(TimeNs t_ns);

  std::vector<OutageWindow> scheduled_;  // sorted by start
  size_t scheduled_begun_ = 0;           // scheduled_[0..n) have start <= latest query
  double rate_hz_;
  TimeNs duration_ns_;
  OutageKind kind_;
  Random random_;
  std::optional<OutageWindow> next_random_;  // the first random window not yet over
  uint64_t begun_ = 0;
  bool next_random_counted_ = false;
};

}  // namespace rig::links
