#pragma once
// A hal::Clock in test-owned simulated time. sleep_until_us() is the only
// thing that moves time (as on the host port in lockstep); before it moves,
// it calls the test's stepper with the interval, so the test advances its
// physics and emulators in between. advance_us() lets adapters charge time a
// real transaction would take (a bus timeout) through the same stepper.
#include <cstdint>
#include <functional>

#include "hal/clock.hpp"

namespace test_support {

class SimClock final : public hal::Clock {
 public:
  using Stepper = std::function<void(hal::TimeUs from_us, hal::TimeUs to_us)>;

  explicit SimClock(hal::TimeUs start_us = 0) : now_us_(start_us) {}
  void set_stepper(Stepper stepper) { stepper_ = std::move(stepper); }

  hal::TimeUs now_us() const override { return now_us_; }
  void sleep_until_us(hal::TimeUs t_us) override;
  void advance_us(hal::TimeUs dt_us) { sleep_until_us(now_us_ + dt_us); }
  uint64_t sleeps() const { return sleeps_; }

 private:
  hal::TimeUs now_us_;
  Stepper stepper_;
  uint64_t sleeps_ = 0;
};

// Counts simulated microseconds at 168 MHz (the STM32F407's core clock), so
// figures read like the board's.
class SimCycleCounter final : public hal::CycleCounter {
 public:
  explicit SimCycleCounter(const hal::Clock& clock) : clock_(clock) {}
  uint32_t cycles() const override { return static_cast<uint32_t>(clock_.now_us() * 168u); }
  uint32_t cycles_per_second() const override { return 168000000u; }

 private:
  const hal::Clock& clock_;
};

}  // namespace test_support
