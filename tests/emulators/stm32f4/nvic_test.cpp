// Nvic against the ARMv7-M exception model (ARMv7-M ARM B1.5.4, PM0214 4.3).
#include "emulators/stm32f4/nvic.hpp"

#include <gtest/gtest.h>

namespace {

using namespace emulators::stm32f4;

TEST(Stm32f4Nvic, OnlyTheUpperFourPriorityBitsAreImplemented) {
  Nvic n;
  n.set_priority_byte(exc::irq(5), 0x5F);
  EXPECT_EQ(n.priority_byte(exc::irq(5)), 0x50);
  EXPECT_EQ(n.priority(exc::hard_fault), -1);
  EXPECT_EQ(n.priority(exc::nmi), -2);
  n.set_priority_byte(exc::hard_fault, 0x10);  // fixed: ignored
  EXPECT_EQ(n.priority(exc::hard_fault), -1);
}

TEST(Stm32f4Nvic, APendingDisabledInterruptNeverPreempts) {
  Nvic n;
  n.set_pending(exc::irq(3));
  EXPECT_EQ(n.preempting(kNoExceptionPriority), 0);
  n.set_enabled(exc::irq(3), true);
  EXPECT_EQ(n.preempting(kNoExceptionPriority), exc::irq(3));
}

TEST(Stm32f4Nvic, LowerValueWinsAndTiesGoToTheLowerNumber) {
  Nvic n;
  for (int i : {1, 2, 3}) {
    n.set_enabled(exc::irq(i), true);
    n.set_pending(exc::irq(i));
  }
  n.set_priority_byte(exc::irq(1), 0x40);
  n.set_priority_byte(exc::irq(2), 0x20);
  n.set_priority_byte(exc::irq(3), 0x20);
  EXPECT_EQ(n.highest_pending(), exc::irq(2));
}

TEST(Stm32f4Nvic, PrigroupSplitsGroupFromSubpriority) {
  Nvic n;
  n.set_enabled(exc::irq(0), true);
  n.set_enabled(exc::irq(1), true);
  n.set_priority_byte(exc::irq(0), 0x40);
  n.set_priority_byte(exc::irq(1), 0x50);
  n.activate(exc::irq(1));  // running at 0x50
  n.set_pending(exc::irq(0));
  // PRIGROUP 3: group = bits 7:4 -> 0x40 preempts 0x50.
  n.set_prigroup(3);
  EXPECT_EQ(n.preempting(n.execution_priority(false, 0, false)), exc::irq(0));
  // PRIGROUP 5: group = bits 7:6 -> both are group 0x40: no preemption.
  n.set_prigroup(5);
  EXPECT_EQ(n.group_priority(0x50), 0x40);
  EXPECT_EQ(n.preempting(n.execution_priority(false, 0, false)), 0);
}

TEST(Stm32f4Nvic, PrimaskBasepriAndFaultmaskRaiseTheExecutionPriority) {
  Nvic n;
  EXPECT_EQ(n.execution_priority(false, 0, false), kNoExceptionPriority);
  EXPECT_EQ(n.execution_priority(true, 0, false), 0);
  EXPECT_EQ(n.execution_priority(false, 0x60, false), 0x60);
  EXPECT_EQ(n.execution_priority(false, 0x6F, false), 0x60);  // unimplemented bits ignored
  EXPECT_EQ(n.execution_priority(false, 0, true), -1);
  n.set_enabled(exc::irq(0), true);
  n.set_priority_byte(exc::irq(0), 0x60);
  n.set_pending(exc::irq(0));
  EXPECT_EQ(n.preempting(n.execution_priority(false, 0x60, false)), 0);  // BASEPRI masks equal priority
  EXPECT_EQ(n.preempting(n.execution_priority(false, 0x70, false)), exc::irq(0));
  EXPECT_EQ(n.preempting(n.execution_priority(true, 0, false)), 0);
}

TEST(Stm32f4Nvic, ALevelInterruptStillAssertedAtReturnIsPendedAgain) {
  Nvic n;
  n.set_enabled(exc::irq(37), true);
  n.set_irq_line(37, true);
  EXPECT_TRUE(n.pending(exc::irq(37)));
  n.activate(exc::irq(37));
  EXPECT_FALSE(n.pending(exc::irq(37)));
  n.deactivate(exc::irq(37));  // the handler did not clear the source
  EXPECT_TRUE(n.pending(exc::irq(37)));
  n.activate(exc::irq(37));
  n.set_irq_line(37, false);
  n.deactivate(exc::irq(37));
  EXPECT_FALSE(n.pending(exc::irq(37)));
}

TEST(Stm32f4Nvic, ClearingPendingOfAnAssertedLineRependsIt) {
  Nvic n;
  n.set_irq_line(4, true);
  n.clear_pending(exc::irq(4));
  EXPECT_TRUE(n.pending(exc::irq(4)));
  n.set_irq_line(4, false);
  n.clear_pending(exc::irq(4));
  EXPECT_FALSE(n.pending(exc::irq(4)));
}

TEST(Stm32f4Nvic, RettobaseIsTrueOnlyWithOneActiveException) {
  Nvic n;
  n.activate(exc::systick);
  EXPECT_TRUE(n.only_active(exc::systick));
  n.activate(exc::irq(1));
  EXPECT_FALSE(n.only_active(exc::irq(1)));
}

TEST(Stm32f4Nvic, ConfigurableFaultsStartDisabledTheRestEnabled) {
  Nvic n;
  EXPECT_FALSE(n.enabled(exc::usage_fault));
  EXPECT_FALSE(n.enabled(exc::bus_fault));
  EXPECT_FALSE(n.enabled(exc::mem_manage));
  EXPECT_TRUE(n.enabled(exc::hard_fault));
  EXPECT_TRUE(n.enabled(exc::systick));
  EXPECT_TRUE(n.enabled(exc::pendsv));
  EXPECT_FALSE(n.enabled(exc::irq(0)));
}

}  // namespace
