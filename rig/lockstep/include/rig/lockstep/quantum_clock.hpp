#pragma once
// The trial's simulated time (docs/lockstep.md): quanta of q us, each cut
// into physics steps of s us (q a multiple of s), from 0 to the scenario's
// end, which a collision may bring forward. Plain arithmetic, no I/O.
#include <cstdint>
#include <optional>
#include <string>

#include "protocols/lockstep.hpp"

namespace rig::lockstep {

using protocols::lockstep::TimeUs;

class QuantumClock {
 public:
  // nullopt, with `error` naming the values, unless quantum_us is a positive
  // multiple of a positive physics_step_us.
  static std::optional<QuantumClock> make(TimeUs quantum_us, TimeUs physics_step_us, TimeUs end_us,
                                          std::string& error);

  TimeUs quantum_us() const { return quantum_us_; }
  TimeUs physics_step_us() const { return step_us_; }
  TimeUs now_us() const { return now_us_; }
  // End of the current quantum (now, next].
  TimeUs next_us() const { return now_us_ + quantum_us_; }
  TimeUs end_us() const { return end_us_; }   // the scenario's end
  TimeUs stop_us() const { return stop_us_; } // end, or earlier after a collision
  bool running() const { return now_us_ < stop_us_; }
  // The quantum after the current one lies inside the run: a firmware that
  // needs nothing of it from the world may be granted it ahead.
  bool following_quantum_runs() const { return next_us() + quantum_us_ <= stop_us_; }
  void advance() { now_us_ = next_us(); }
  // Stops the run no later than t_us (never extends it).
  void stop_no_later_than(TimeUs t_us) {
    if (t_us < stop_us_) stop_us_ = t_us;
  }
  // Simulated time reached the scenario's end (not cut short).
  bool reached_end() const { return now_us_ >= end_us_; }

  // Physics steps of the current quantum: [now, next) in steps.
  TimeUs steps_per_quantum() const { return quantum_us_ / step_us_; }
  TimeUs step_start_us(TimeUs k) const { return now_us_ + k * step_us_; }

 private:
  QuantumClock(TimeUs quantum_us, TimeUs step_us, TimeUs end_us)
      : quantum_us_(quantum_us), step_us_(step_us), end_us_(end_us), stop_us_(end_us) {}
  TimeUs quantum_us_, step_us_, end_us_, stop_us_;
  TimeUs now_us_ = 0;
};

// A firmware whose only need from the world in the next quantum is a camera
// frame may be granted that quantum ahead (it runs while the world steps)
// when no frame falls due in it: next_frame_us lies beyond its end.
bool may_grant_ahead(const QuantumClock& clock, bool streaming, TimeUs next_frame_us);

// Events timed in a quantum (PWM changes) take effect at the first physics
// step that starts at or after their time; those after the last step's start
// take effect at the next quantum's first step. Calls apply(i) for events
// [from, n) due by step_start_us and returns the first not yet due.
template <typename TimeOf, typename Apply>
size_t apply_due(size_t from, size_t n, TimeUs step_start_us, TimeOf time_of, Apply apply) {
  for (; from < n && time_of(from) <= step_start_us; ++from) apply(from);
  return from;
}

}  // namespace rig::lockstep
