#include "rig/links/outage_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace rig::links {

namespace {

TimeNs end_of(const OutageWindow& w) { return w.start_ns + w.duration_ns; }

}  // namespace

OutageSchedule::OutageSchedule(const FaultConfig& faults, uint64_t stream_seed)
    : scheduled_(faults.outage_windows),
      rate_hz_(faults.outage_rate_hz),
      duration_ns_(faults.outage_duration_ns),
      kind_(faults.outage_kind),
      random_(stream_seed) {
  std::stable_sort(scheduled_.begin(), scheduled_.end(),
                   [](const OutageWindow& a, const OutageWindow& b) { return a.start_ns < b.start_ns; });
  if (rate_hz_ > 0.0 && duration_ns_ > 0) {
    const double gap_ns = random_.exponential(static_cast<double>(kNsPerSecond) / rate_hz_);
    next_random_ = OutageWindow{static_cast<TimeNs>(std::llround(gap_ns)), duration_ns_, kind_};
  }
}

void OutageSchedule::advance_random(TimeNs t_ns) {
  while (next_random_ && end_of(*next_random_) <= t_ns) {
    if (!next_random_counted_) ++begun_;
    next_random_counted_ = false;
    // Gaps are measured from the end of the previous outage, so windows never overlap.
    const double gap_ns = random_.exponential(static_cast<double>(kNsPerSecond) / rate_hz_);
    const TimeNs start = end_of(*next_random_) + 1 + static_cast<TimeNs>(std::llround(gap_ns));
    next_random_ = OutageWindow{start, duration_ns_, kind_};
  }
}

void OutageSchedule::count_begun(TimeNs t_ns) {
  while (scheduled_begun_ < scheduled_.size() && scheduled_[scheduled_begun_].start_ns <= t_ns) {
    ++scheduled_begun_;
    ++begun_;
  }
  if (next_random_ && !next_random_counted_ && next_random_->start_ns <= t_ns) {
    next_random_counted_ = true;
    ++begun_;
  }
}

std::optional<OutageWindow> OutageSchedule::covering(TimeNs t_ns) {
  advance_random(t_ns);
  count_begun(t_ns);
  if (next_random_ && next_random_->start_ns <= t_ns) return next_random_;
  for (size_t i = 0; i < scheduled_begun_; ++i)
    if (end_of(scheduled_[i]) > t_ns) return scheduled_[i];
  return std::nullopt;
}

}  // namespace rig::links
