#pragma once
// Real-time pass-through: when a real board sits on a link (/dev/ttyUSB0),
// simulated time follows the wall clock at a speed factor (1 = real time),
// and the same Link model runs with times from this clock. The wall clock is
// the caller's (a function returning nanoseconds of a monotonic clock, e.g.
// std::chrono::steady_clock in the trial loop, a counter in tests), so this
// file stays free of system calls.
#include <functional>

#include "rig/links/link.hpp"

namespace rig::links {

class RealTimeClock {
 public:
  using WallNs = std::function<TimeNs()>;

  // Simulated time sim_origin_ns corresponds to the wall reading taken now.
  // speed_factor: simulated seconds per wall second, (0, 1000]; throws
  // std::invalid_argument outside.
  RealTimeClock(WallNs wall_now_ns, double speed_factor, TimeNs sim_origin_ns = 0);

  TimeNs now_sim_ns() const;
  // The wall reading at which simulated time reaches sim_ns (for a poll
  // timeout until the next delivery); the origin's reading for times before it.
  TimeNs wall_ns_at(TimeNs sim_ns) const;
  double speed_factor() const { return speed_factor_; }

 private:
  WallNs wall_now_ns_;
  double speed_factor_;
  TimeNs wall_origin_ns_;
  TimeNs sim_origin_ns_;
};

// A Link driven by a RealTimeClock: writes are stamped with the clock's
// simulated time as they are read from the device, and what is due is what
// is due now.
class RealTimeLink {
 public:
  RealTimeLink(Link& link, const RealTimeClock& clock) : link_(link), clock_(clock) {}

  const WriteRecord& send(Direction dir, std::span<const uint8_t> bytes) {
    return link_.send(dir, clock_.now_sim_ns(), bytes);
  }
  std::vector<Delivery> take_due(Direction dir) { return link_.take_due(dir, clock_.now_sim_ns()); }
  // Wall reading to wake at for the next delivery of `dir`, if any is queued.
  std::optional<TimeNs> wake_wall_ns(Direction dir) const;

 private:
  Link& link_;
  const RealTimeClock& clock_;
};

}  // namespace rig::links
