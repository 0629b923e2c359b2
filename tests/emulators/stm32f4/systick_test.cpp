// SysTick against PM0214 4.5 / ARMv7-M B3.3: reload period LOAD + 1,
// COUNTFLAG set at each 1 -> 0 transition and cleared on read, VAL writes
// clear the counter, TICKINT pends the exception, CLKSOURCE 0 = HCLK/8.
#include "emulators/stm32f4/systick.hpp"

#include <gtest/gtest.h>

namespace {

using namespace emulators::stm32f4;

struct Fixture {
  SimClock clock{16'000'000};
  Nvic nvic;
  SysTick st{clock, nvic};
  std::string why;
  uint32_t rd(uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(st.read(off, v, why)) << why;
    return v;
  }
  void wr(uint32_t off, uint32_t v) { EXPECT_TRUE(st.write(off, v, why)) << why; }
};

TEST(Stm32f4SysTick, CountsDownFromLoadAndWrapsEveryLoadPlusOneCycles) {
  Fixture f;
  f.wr(systick::LOAD, 99);
  f.wr(systick::VAL, 0);
  f.wr(systick::CTRL, systick::kEnable | systick::kClkSourceCpu);
  f.clock.add_cycles(1);
  EXPECT_EQ(f.rd(systick::VAL), 99u);  // first tick reloads
  f.clock.add_cycles(99);
  EXPECT_EQ(f.rd(systick::VAL), 0u);
  EXPECT_TRUE(f.rd(systick::CTRL) & systick::kCountFlag);
  EXPECT_FALSE(f.rd(systick::CTRL) & systick::kCountFlag);  // cleared by the read
  f.clock.add_cycles(1);
  EXPECT_EQ(f.rd(systick::VAL), 99u);
  f.clock.add_cycles(100);
  EXPECT_EQ(f.rd(systick::VAL), 99u);  // one period later
  EXPECT_TRUE(f.rd(systick::CTRL) & systick::kCountFlag);
}

TEST(Stm32f4SysTick, NextEventIsTheNextZeroCrossing) {
  Fixture f;
  f.wr(systick::LOAD, 999);
  f.wr(systick::CTRL, systick::kEnable | systick::kClkSourceCpu | systick::kTickInt);
  EXPECT_EQ(f.st.next_event_cycle(), 1000u);  // reload tick + 999 counts
  f.clock.add_cycles(1000);
  f.st.advance();
  EXPECT_TRUE(f.nvic.pending(exc::systick));
  EXPECT_EQ(f.st.next_event_cycle(), 2000u);
}

TEST(Stm32f4SysTick, WithoutTickintNoExceptionIsPended) {
  Fixture f;
  f.wr(systick::LOAD, 9);
  f.wr(systick::CTRL, systick::kEnable | systick::kClkSourceCpu);
  f.clock.add_cycles(50);
  f.st.advance();
  EXPECT_FALSE(f.nvic.pending(exc::systick));
  EXPECT_TRUE(f.rd(systick::CTRL) & systick::kCountFlag);
}

TEST(Stm32f4SysTick, ExternalClockIsHclkOverEight) {
  Fixture f;
  f.wr(systick::LOAD, 9);
  f.wr(systick::CTRL, systick::kEnable);  // CLKSOURCE = 0
  EXPECT_EQ(f.st.next_event_cycle(), 80u);
  f.clock.add_cycles(8);
  EXPECT_EQ(f.rd(systick::VAL), 9u);
  f.clock.add_cycles(8 * 4);
  EXPECT_EQ(f.rd(systick::VAL), 5u);
}

TEST(Stm32f4SysTick, DisabledCounterHoldsItsValue) {
  Fixture f;
  f.wr(systick::LOAD, 99);
  f.wr(systick::CTRL, systick::kEnable | systick::kClkSourceCpu);
  f.clock.add_cycles(11);
  EXPECT_EQ(f.rd(systick::VAL), 89u);
  f.wr(systick::CTRL, systick::kClkSourceCpu);
  f.clock.add_cycles(500);
  EXPECT_EQ(f.rd(systick::VAL), 89u);
  EXPECT_EQ(f.st.next_event_cycle(), kNever);
  f.wr(systick::VAL, 1234);  // any write clears it
  EXPECT_EQ(f.rd(systick::VAL), 0u);
}

TEST(Stm32f4SysTick, CalibIsReportedUnmodelled) {
  Fixture f;
  uint32_t v;
  EXPECT_FALSE(f.st.read(systick::CALIB, v, f.why));
  EXPECT_NE(f.why.find("CALIB"), std::string::npos);
}

}  // namespace
