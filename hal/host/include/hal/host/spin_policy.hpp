#pragma once
// Spin-then-block for waits on the rig's sockets (docs/lockstep.md, "Wall
// time"). Used by the host port and by the rig's end (rig/process).
#include <cstdint>

namespace hal::host {

// How long to spin before blocking on a reply, learnt per wait site: spin
// while replies tend to come within kReplySpinNs (the FC's sensor-bus
// responses and grants); stop once kMaxMisses more spins came to nothing
// than caught their reply (the detector waits most of every quantum for its
// next grant, and spinning there would take the core the FC and the rig
// need); try again after kRetryAfter waits. Wall time only: simulated time
// never sees it.
class SpinPolicy {
 public:
  static constexpr uint64_t kReplySpinNs = 30'000;
  static constexpr int kMaxMisses = 8;
  static constexpr int kRetryAfter = 256;
  uint64_t budget_ns() {
    if (misses_ < kMaxMisses) return kReplySpinNs;
    if (++skipped_ < kRetryAfter) return 0;
    skipped_ = 0;
    misses_ = kMaxMisses - 1;  // one more try
    return kReplySpinNs;
  }
  void hit() {
    if (misses_ > 0) --misses_;
  }
  void miss() { ++misses_; }
  // The outcome of one spin: caught its reply or not, after spent_ns of wall time.
  void record(bool caught, uint64_t spent_ns) {
    if (caught && spent_ns <= kLateAfterNs) hit();
    else miss();
  }
  // A catch later than this was not the spin's doing (see above).
  static constexpr uint64_t kLateAfterNs = 2 * kReplySpinNs;

 private:
  int misses_ = 0;
  int skipped_ = 0;
};

}  // namespace hal::host
