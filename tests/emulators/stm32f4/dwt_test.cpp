// DWT CYCCNT (ARMv7-M C1.8.8): counts core cycles only with DEMCR.TRCENA
// and CTRL.CYCCNTENA, keeps its value while stopped, and is writable.
#include "emulators/stm32f4/dwt.hpp"

#include <gtest/gtest.h>

namespace {

using namespace emulators::stm32f4;

TEST(Stm32f4Dwt, CyccntCountsOnlyWhenTraceAndCounterAreEnabled) {
  SimClock clock{168'000'000};
  Dwt d{clock};
  std::string why;
  ASSERT_TRUE(d.write(dwt::CTRL, 4, dwt::kCycCntEna, why)) << why;
  clock.add_cycles(100);
  EXPECT_EQ(d.cyccnt(), 0u);  // TRCENA still off
  d.set_trace_enabled(true);
  clock.add_cycles(100);
  EXPECT_EQ(d.cyccnt(), 100u);
  ASSERT_TRUE(d.write(dwt::CTRL, 4, 0, why));
  clock.add_cycles(100);
  EXPECT_EQ(d.cyccnt(), 100u);
  ASSERT_TRUE(d.write(dwt::CYCCNT, 4, 0xFFFFFFF0u, why));
  ASSERT_TRUE(d.write(dwt::CTRL, 4, dwt::kCycCntEna, why));
  clock.add_cycles(0x20);
  EXPECT_EQ(d.cyccnt(), 0x10u);  // wraps at 32 bits
}

TEST(Stm32f4Dwt, OtherCountersAreRefused) {
  SimClock clock{168'000'000};
  Dwt d{clock};
  std::string why;
  EXPECT_FALSE(d.write(dwt::CTRL, 4, dwt::kCycCntEna | (1u << 17), why));  // CPIEVTENA
  uint32_t v;
  EXPECT_FALSE(d.read(0x008, 4, v, why));  // CPICNT
  uint32_t ctrl = 0;
  ASSERT_TRUE(d.read(dwt::CTRL, 4, ctrl, why));
  EXPECT_EQ(ctrl >> 28, 4u);  // NUMCOMP
}

}  // namespace
