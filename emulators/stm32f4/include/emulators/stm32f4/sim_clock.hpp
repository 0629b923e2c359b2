#pragma once
// Simulated time of the emulated board, driven by the instruction stream.
//
// Time advances in core cycles (one cycle per executed Thumb instruction,
// plus the cycles skipped while the core sleeps). The core clock (HCLK) can
// change while the image runs (the RCC model reports the switch to the PLL),
// so time is kept per clock segment: the picosecond time of a cycle is the
// segment's start time plus the cycles since the segment's start at the
// segment's frequency, in integer arithmetic (deterministic on every host).
#include <cstdint>

namespace emulators::stm32f4 {

constexpr uint64_t kPsPerSecond = 1'000'000'000'000ull;
constexpr uint64_t kPsPerUs = 1'000'000ull;
constexpr uint64_t kNever = UINT64_MAX;

// Products of cycles and picoseconds per second overflow 64 bits.
__extension__ typedef unsigned __int128 WideUint;

class SimClock {
 public:
  explicit SimClock(uint32_t hz) : hz_(hz) {}

  uint64_t cycles() const { return cycles_; }
  uint32_t hz() const { return hz_; }
  uint64_t now_ps() const { return ps_at(cycles_); }

  void add_cycles(uint64_t n) { cycles_ += n; }
  // Jumps forward (sleeping core); never backwards.
  void advance_to_cycle(uint64_t cycle) {
    if (cycle > cycles_) cycles_ = cycle;
  }

  uint64_t ps_at(uint64_t cycle) const {
    const WideUint since = cycle - segment_cycle_;
    return segment_ps_ + static_cast<uint64_t>(since * kPsPerSecond / hz_);
  }
  // The first cycle whose time is at or after `ps` (kNever stays kNever).
  uint64_t cycle_at_or_after(uint64_t ps) const {
    if (ps == kNever) return kNever;
    if (ps <= segment_ps_) return segment_cycle_;
    const WideUint span = ps - segment_ps_;
    const WideUint c = (span * hz_ + kPsPerSecond - 1) / kPsPerSecond;
    return segment_cycle_ + static_cast<uint64_t>(c);
  }

  // A new core clock from the current cycle on.
  void set_hz(uint32_t hz) {
    if (hz == hz_ || hz == 0) return;
    segment_ps_ = now_ps();
    segment_cycle_ = cycles_;
    hz_ = hz;
  }

 private:
  uint32_t hz_;
  uint64_t cycles_ = 0;
  uint64_t segment_cycle_ = 0;
  uint64_t segment_ps_ = 0;
};

}  // namespace emulators::stm32f4
