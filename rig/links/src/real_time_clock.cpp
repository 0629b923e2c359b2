#include "rig/links/real_time_clock.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rig::links {

RealTimeClock::RealTimeClock(WallNs wall_now_ns, double speed_factor, TimeNs sim_origin_ns)
    : wall_now_ns_(std::move(wall_now_ns)), speed_factor_(speed_factor), sim_origin_ns_(sim_origin_ns) {
  if (!wall_now_ns_) throw std::invalid_argument("RealTimeClock: no wall clock given");
  if (!(speed_factor > 0.0 && speed_factor <= 1000.0))
    throw std::invalid_argument("RealTimeClock: speed_factor " + std::to_string(speed_factor) +
                                " is outside (0, 1000]");
  wall_origin_ns_ = wall_now_ns_();
}

TimeNs RealTimeClock::now_sim_ns() const {
  const TimeNs wall = wall_now_ns_();
  const TimeNs elapsed = wall > wall_origin_ns_ ? wall - wall_origin_ns_ : 0;
  return sim_origin_ns_ + static_cast<TimeNs>(std::floor(static_cast<double>(elapsed) * speed_factor_));
}

TimeNs RealTimeClock::wall_ns_at(TimeNs sim_ns) const {
  if (sim_ns <= sim_origin_ns_) return wall_origin_ns_;
  const double wall_elapsed = static_cast<double>(sim_ns - sim_origin_ns_) / speed_factor_;
  return wall_origin_ns_ + static_cast<TimeNs>(std::ceil(wall_elapsed));
}

std::optional<TimeNs> RealTimeLink::wake_wall_ns(Direction dir) const {
  const std::optional<TimeNs> next = link_.next_delivery_ns(dir);
  if (!next) return std::nullopt;
  return clock_.wall_ns_at(*next);
}

}  // namespace rig::links
