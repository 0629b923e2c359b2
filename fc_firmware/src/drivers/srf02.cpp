#include "fc/drivers/srf02.hpp"

namespace fc::drivers {

bool Srf02::trigger(hal::TimeUs now_us) {
  waiting_ = health_.record(bus_.write_reg(addr7_, 0, kCmdRangeCm, kTimeoutUs), kLossLimit);
  triggered_us_ = now_us;
  return waiting_;
}

DeviceState Srf02::init(hal::TimeUs now_us) {
  health_.state = DeviceState::not_started;
  uint8_t regs[2] = {};
  if (!health_.record(bus_.read_regs(addr7_, 0, regs, 2, kTimeoutUs), kLossLimit))
    return health_.state = DeviceState::absent;
  if (regs[1] != kUnusedRegValue) return health_.state = DeviceState::wrong_identity;
  if (!trigger(now_us)) return health_.state = DeviceState::absent;
  return health_.state = DeviceState::ok;
}

bool Srf02::update(hal::TimeUs now_us, RangeSample& out) {
  if (!health_.usable()) return false;
  if (!waiting_) {
    // the last trigger failed: try again, once per cycle at most
    trigger(now_us);
    return false;
  }
  if (now_us - triggered_us_ < kRangingWaitUs) return false;

  uint8_t regs[6] = {};
  const hal::Status s = bus_.read_regs(addr7_, 0, regs, 6, kTimeoutUs);
  if (s == hal::Status::nack && now_us - triggered_us_ < kResultDeadlineUs)
    return false;  // still ranging: the SRF02 does not answer until it is done
  if (!health_.record(s, kLossLimit)) {
    waiting_ = false;  // re-trigger on the next call: one transaction per call at most
    return false;
  }
  ++rangings_;
  const uint16_t cm = static_cast<uint16_t>((regs[2] << 8) | regs[3]);
  trigger(now_us);
  if (regs[1] != kUnusedRegValue || cm == 0 || static_cast<float>(cm) * 0.01f > kMaxRangeM) {
    ++health_.invalid_data;
    return false;
  }
  min_cm_ = static_cast<uint16_t>((regs[4] << 8) | regs[5]);
  const bool at_minimum = cm <= min_cm_ + 1u;
  identical_ = (cm == last_cm_ && !at_minimum) ? static_cast<uint16_t>(identical_ + 1) : 0;
  last_cm_ = cm;
  if (identical_ + 1 >= kStuckReadings) {
    if (health_.state != DeviceState::lost) ++health_.stuck_events;
    health_.state = DeviceState::lost;
    return false;
  }
  out.range_m = static_cast<float>(cm) * 0.01f;
  out.measured_us = now_us;
  return true;
}

}  // namespace fc::drivers
