#pragma once
// The bookkeeping of the camera's frame buffers, apart from the registers so
// that the host tests (tests/board/) can drive it through every order of
// events. Each buffer is free, being captured into, ready (the newest
// complete frame, not taken yet) or held by the firmware. The rules that make
// capture tear-free: the DMA only ever gets a free buffer; a held buffer is
// only freed by the firmware; a newer complete frame frees (drops) an older
// ready one. The caller serialises calls (DcmiCamera masks interrupts around
// the thread-side ones).
#include <cstdint>

namespace hal::stm32f4 {

class FrameSlots {
 public:
  static constexpr uint8_t kMaxBuffers = 4;
  static constexpr int8_t kNone = -1;

  void reset(uint8_t count) {
    count_ = count > kMaxBuffers ? kMaxBuffers : count;
    for (State& s : state_) s = State::free;
    capturing_ = ready_ = held_ = kNone;
    dropped_ = 0;
  }

  // Picks a free buffer for the next capture; kNone when capture is already
  // running or no buffer is free (capture pauses until release()).
  int8_t start_capture() {
    if (capturing_ != kNone) return kNone;
    for (uint8_t i = 0; i < count_; ++i) {
      if (state_[i] == State::free) {
        state_[i] = State::capturing;
        capturing_ = static_cast<int8_t>(i);
        return capturing_;
      }
    }
    return kNone;
  }

  // The capture finished: it becomes the ready frame. Returns its index.
  int8_t complete() {
    const int8_t done = capturing_;
    if (done == kNone) return kNone;
    if (ready_ != kNone) {
      state_[ready_] = State::free;
      ++dropped_;
    }
    state_[done] = State::ready;
    ready_ = done;
    capturing_ = kNone;
    return done;
  }

  // The firmware takes the ready frame (and gives back one it still held).
  int8_t acquire() {
    if (ready_ == kNone) return kNone;
    if (held_ != kNone) state_[held_] = State::free;
    held_ = ready_;
    state_[held_] = State::held;
    ready_ = kNone;
    return held_;
  }

  void release() {
    if (held_ == kNone) return;
    state_[held_] = State::free;
    held_ = kNone;
  }

  uint8_t count() const { return count_; }
  int8_t capturing() const { return capturing_; }
  int8_t ready() const { return ready_; }
  int8_t held() const { return held_; }
  uint32_t dropped() const { return dropped_; }
  bool is_free(uint8_t i) const { return i < count_ && state_[i] == State::free; }

 private:
  enum class State : uint8_t { free, capturing, ready, held };
  State state_[kMaxBuffers] = {};
  uint8_t count_ = 0;
  int8_t capturing_ = kNone;
  int8_t ready_ = kNone;
  int8_t held_ = kNone;
  uint32_t dropped_ = 0;
};

}  // namespace hal::stm32f4
