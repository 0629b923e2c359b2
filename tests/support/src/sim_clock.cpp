#include "test_support/sim_clock.hpp"

namespace test_support {

void SimClock::sleep_until_us(hal::TimeUs t_us) {
  ++sleeps_;
  if (t_us <= now_us_) return;
  const hal::TimeUs from = now_us_;
  if (stepper_) stepper_(from, t_us);
  now_us_ = t_us;
}

}  // namespace test_support
