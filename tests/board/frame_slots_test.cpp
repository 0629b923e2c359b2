// The camera's buffer rules (hal/stm32f4/frame_slots.hpp) under every order
// of DMA completions and firmware acquire/release: the buffer being captured
// into is never the one the firmware holds or the ready one, frames are
// dropped only when a newer one replaces them, and capture pauses only when
// two buffers leave no free one.
#include "hal/stm32f4/frame_slots.hpp"

#include <gtest/gtest.h>

#include <random>

using hal::stm32f4::FrameSlots;

namespace {

void expect_consistent(const FrameSlots& s) {
  const int8_t c = s.capturing(), r = s.ready(), h = s.held();
  if (c != FrameSlots::kNone) {
    EXPECT_NE(c, r);
    EXPECT_NE(c, h);
  }
  if (r != FrameSlots::kNone) {
    EXPECT_NE(r, h);
  }
  int busy = 0;
  for (uint8_t i = 0; i < s.count(); ++i) busy += s.is_free(i) ? 0 : 1;
  EXPECT_EQ(busy, (c != FrameSlots::kNone) + (r != FrameSlots::kNone) + (h != FrameSlots::kNone));
}

}  // namespace

TEST(Stm32f4FrameSlots, NewerFrameReplacesUnreadOneAndCountsTheDrop) {
  FrameSlots s;
  s.reset(3);
  ASSERT_EQ(s.start_capture(), 0);
  EXPECT_EQ(s.start_capture(), FrameSlots::kNone);  // already capturing
  EXPECT_EQ(s.complete(), 0);
  ASSERT_EQ(s.start_capture(), 1);
  EXPECT_EQ(s.complete(), 1);  // frame 0 was never taken
  EXPECT_EQ(s.dropped(), 1u);
  EXPECT_EQ(s.ready(), 1);
  EXPECT_EQ(s.acquire(), 1);
  EXPECT_EQ(s.acquire(), FrameSlots::kNone);  // nothing newer
  expect_consistent(s);
}

TEST(Stm32f4FrameSlots, HeldBufferIsNeverCapturedInto) {
  FrameSlots s;
  s.reset(3);
  s.start_capture();
  s.complete();
  const int8_t held = s.acquire();
  for (int frame = 0; frame < 50; ++frame) {
    const int8_t target = s.start_capture();
    ASSERT_NE(target, FrameSlots::kNone) << "three buffers never pause";
    ASSERT_NE(target, held);
    s.complete();
    expect_consistent(s);
  }
  EXPECT_EQ(s.held(), held);
  EXPECT_EQ(s.dropped(), 49u);
}

TEST(Stm32f4FrameSlots, TwoBuffersPauseWhileOneIsHeldAndOneReady) {
  FrameSlots s;
  s.reset(2);
  s.start_capture();
  s.complete();
  const int8_t held = s.acquire();
  const int8_t other = s.start_capture();
  ASSERT_NE(other, held);
  s.complete();
  EXPECT_EQ(s.start_capture(), FrameSlots::kNone);  // no free buffer: pause
  s.release();
  EXPECT_EQ(s.start_capture(), held);  // the released one resumes capture
  EXPECT_EQ(s.dropped(), 0u);
  expect_consistent(s);
}

TEST(Stm32f4FrameSlots, AcquireWithoutReleaseGivesTheOlderFrameBack) {
  FrameSlots s;
  s.reset(2);
  s.start_capture();
  s.complete();
  const int8_t first = s.acquire();
  s.start_capture();
  s.complete();
  const int8_t second = s.acquire();
  EXPECT_NE(first, second);
  EXPECT_TRUE(s.is_free(static_cast<uint8_t>(first)));
  expect_consistent(s);
}

TEST(Stm32f4FrameSlots, RandomOrdersKeepEveryRule) {
  for (uint8_t buffers = 2; buffers <= 4; ++buffers) {
    std::mt19937 rng(1234 + buffers);  // fixed seed: the same sequence every run
    FrameSlots s;
    s.reset(buffers);
    uint32_t completed = 0, taken = 0;
    for (int step = 0; step < 20000; ++step) {
      switch (rng() % 4) {
        case 0:
          if (s.capturing() == FrameSlots::kNone) {
            const int8_t t = s.start_capture();
            if (t == FrameSlots::kNone) {
              // Pausing is allowed only with two buffers, one held, one ready.
              ASSERT_EQ(buffers, 2);
              ASSERT_NE(s.held(), FrameSlots::kNone);
              ASSERT_NE(s.ready(), FrameSlots::kNone);
            }
          }
          break;
        case 1:
          if (s.complete() != FrameSlots::kNone) ++completed;
          break;
        case 2:
          if (s.acquire() != FrameSlots::kNone) ++taken;
          break;
        case 3:
          s.release();
          break;
      }
      expect_consistent(s);
      if (::testing::Test::HasFailure()) return;
    }
    // Every completed frame was either taken, dropped, or is still ready.
    EXPECT_EQ(completed, taken + s.dropped() + (s.ready() != FrameSlots::kNone ? 1u : 0u));
  }
}
