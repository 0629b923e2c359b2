// PollSkipper: a wait loop is fast-forwarded only when it is one (the same
// block reading the same status value, the clock read in between, nothing
// else touched, a steady period), and only by whole iterations that end at
// or before the limit.
#include "emulators/stm32f4/poll_skipper.hpp"

#include <gtest/gtest.h>

namespace {

using emulators::stm32f4::PollSkipper;

constexpr uint32_t kI2c1Sr1 = 0x40005414u;
constexpr uint32_t kBlock = 0x08001234u;
constexpr uint64_t kNoLimit = ~uint64_t{0};

// Three iterations of `period` cycles from `start`, each reading the clock
// and then SR1 = value; returns what the third read skipped.
uint64_t three_polls(PollSkipper& p, uint64_t start, uint64_t period, uint64_t limit, uint32_t value = 0x0001) {
  uint64_t skip = 0;
  for (int k = 0; k < 3; ++k) {
    p.on_clock_read();
    skip = p.on_status_read(kI2c1Sr1, value, kBlock, start + static_cast<uint64_t>(k) * period, 0, limit);
    if (k < 2) {
      EXPECT_EQ(skip, 0u) << "iteration " << k << ": no steady period yet";
    }
  }
  return skip;
}

TEST(PollSkipper, ClassifiesTheRegistersItWatches) {
  EXPECT_EQ(PollSkipper::classify_read(0x40005414u), PollSkipper::Access::status);  // I2C1 SR1
  EXPECT_EQ(PollSkipper::classify_read(0x40005818u), PollSkipper::Access::status);  // I2C2 SR2
  EXPECT_EQ(PollSkipper::classify_read(0x40005400u), PollSkipper::Access::status);  // I2C1 CR1 (STOP)
  EXPECT_EQ(PollSkipper::classify_read(0x40013008u), PollSkipper::Access::status);  // SPI1 SR
  EXPECT_EQ(PollSkipper::classify_read(0x40004400u), PollSkipper::Access::status);  // USART2 SR
  EXPECT_EQ(PollSkipper::classify_read(0x40004404u), PollSkipper::Access::other);   // USART2 DR
  EXPECT_EQ(PollSkipper::classify_read(0x40010024u), PollSkipper::Access::other);   // TIM1 CNT: changes without an event
  EXPECT_EQ(PollSkipper::classify_read(0xE000E018u), PollSkipper::Access::clock);   // SysTick VAL
  EXPECT_EQ(PollSkipper::classify_read(0xE000E010u), PollSkipper::Access::clock);   // SysTick CTRL
  EXPECT_EQ(PollSkipper::classify_read(0xE0001004u), PollSkipper::Access::clock);   // DWT CYCCNT
  EXPECT_EQ(PollSkipper::classify_read(0xE000ED04u), PollSkipper::Access::benign);  // SCB ICSR
}

TEST(PollSkipper, ASteadyLoopSkipsWholeIterationsToTheLastReadBeforeTheLimit) {
  PollSkipper p;
  // Reads at 100, 140, 180; limit 1000: reads at 220 .. 980 come before it.
  // Skip 19 iterations (760 cycles): the next read is at 980.
  EXPECT_EQ(three_polls(p, 100, 40, 1000), 760u);
  EXPECT_EQ(p.skips(), 1u);
  EXPECT_EQ(p.skipped_cycles(), 760u);
  // The loop goes on from there: its next read (at 980) is the last one
  // before the limit, so nothing more is skipped.
  p.on_clock_read();
  EXPECT_EQ(p.on_status_read(kI2c1Sr1, 0x0001, kBlock, 180 + 760 + 40, 0, 1000), 0u);
}

TEST(PollSkipper, ALimitOnTheGridIsReadThere) {
  PollSkipper p;
  // Reads at 0, 10, 20; limit 100: the read at 100 sees the event, so skip
  // to just before it (the next read lands on 100).
  EXPECT_EQ(three_polls(p, 0, 10, 100), 70u);
}

// Two iterations of a 40-cycle loop (reads at 100 and 140, the clock read
// before each) and the clock read of the third: what the third read then
// does decides.
PollSkipper after_two_polls() {
  PollSkipper p;
  for (const uint64_t at : {100u, 140u}) {
    p.on_clock_read();
    p.on_status_read(kI2c1Sr1, 1, kBlock, at, 0, kNoLimit);
  }
  p.on_clock_read();
  return p;
}

TEST(PollSkipper, NothingIsSkippedUnlessItIsAPureTimedWait) {
  {  // the baseline: the third read skips
    PollSkipper p = after_two_polls();
    EXPECT_GT(p.on_status_read(kI2c1Sr1, 1, kBlock, 180, 0, kNoLimit), 0u);
  }
  {  // no clock read: a loop bounded by a count of iterations
    PollSkipper p;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p.on_status_read(kI2c1Sr1, 1, kBlock, 100u + 40u * k, 0, kNoLimit), 0u);
  }
  {  // the value changed
    PollSkipper p = after_two_polls();
    EXPECT_EQ(p.on_status_read(kI2c1Sr1, 3, kBlock, 180, 0, kNoLimit), 0u);
  }
  {  // another access in between (a write, another register)
    PollSkipper p = after_two_polls();
    p.on_other_access();
    EXPECT_EQ(p.on_status_read(kI2c1Sr1, 1, kBlock, 180, 0, kNoLimit), 0u);
  }
  {  // an exception taken in between
    PollSkipper p = after_two_polls();
    EXPECT_EQ(p.on_status_read(kI2c1Sr1, 1, kBlock, 180, 1, kNoLimit), 0u);
  }
  {  // another block reads it (another wait)
    PollSkipper p = after_two_polls();
    EXPECT_EQ(p.on_status_read(kI2c1Sr1, 1, kBlock + 8, 180, 0, kNoLimit), 0u);
  }
  {  // an unsteady period
    PollSkipper p = after_two_polls();
    EXPECT_EQ(p.on_status_read(kI2c1Sr1, 1, kBlock, 190, 0, kNoLimit), 0u);
  }
  {  // the limit is less than two iterations on, or already here
    PollSkipper p;
    EXPECT_EQ(three_polls(p, 100, 40, 180 + 79), 0u);
    PollSkipper q;
    EXPECT_EQ(three_polls(q, 100, 40, 0), 0u);
  }
}

}  // namespace
