// The System Control Space register face: NVIC enable/pending words, byte
// priorities, ICSR, AIRCR's key and PRIGROUP, SHCSR, CPACR, DEMCR.
#include "emulators/stm32f4/system_control.hpp"

#include <gtest/gtest.h>

namespace {

using namespace emulators::stm32f4;

struct Fixture {
  SimClock clock{16'000'000};
  Nvic nvic;
  SysTick systick{clock, nvic};
  Dwt dwt{clock};
  SystemControl scs{nvic, systick, dwt};
  std::string why;
  Fixture() { scs.reset(); }
  uint32_t rd(uint32_t off, unsigned size = 4) {
    uint32_t v = 0;
    EXPECT_TRUE(scs.read(off, size, v, why)) << why;
    return v;
  }
  void wr(uint32_t off, uint32_t v, unsigned size = 4) { EXPECT_TRUE(scs.write(off, size, v, why)) << why; }
};

TEST(Stm32f4SystemControl, EnableAndPendingWordsSetAndClear) {
  Fixture f;
  f.wr(scs::ISER + 4, 1u << 5);  // IRQ 37 (USART1)
  EXPECT_TRUE(f.nvic.enabled(exc::irq(37)));
  EXPECT_EQ(f.rd(scs::ICER + 4), 1u << 5);
  f.wr(scs::ICER + 4, 1u << 5);
  EXPECT_FALSE(f.nvic.enabled(exc::irq(37)));
  f.wr(scs::ISPR, 1u);
  EXPECT_TRUE(f.nvic.pending(exc::irq(0)));
  f.wr(scs::ICPR, 1u);
  EXPECT_FALSE(f.nvic.pending(exc::irq(0)));
}

TEST(Stm32f4SystemControl, PrioritiesAreByteAccessible) {
  Fixture f;
  f.wr(scs::IPR + 37, 0x5F, 1);
  EXPECT_EQ(f.nvic.priority_byte(exc::irq(37)), 0x50);
  EXPECT_EQ(f.rd(scs::IPR + 36), 0x5000u);
  f.wr(scs::SHPR3, 0xF0E00000u);  // SysTick 0xF0, PendSV 0xE0
  EXPECT_EQ(f.nvic.priority_byte(exc::systick), 0xF0);
  EXPECT_EQ(f.nvic.priority_byte(exc::pendsv), 0xE0);
  EXPECT_EQ(f.rd(scs::SHPR3 + 3, 1), 0xF0u);
}

TEST(Stm32f4SystemControl, AircrNeedsItsKey) {
  Fixture f;
  f.wr(scs::AIRCR, 5u << 8);  // no VECTKEY: ignored
  EXPECT_EQ(f.nvic.prigroup(), 0u);
  f.wr(scs::AIRCR, (0x05FAu << 16) | (5u << 8));
  EXPECT_EQ(f.nvic.prigroup(), 5u);
  EXPECT_EQ(f.rd(scs::AIRCR), (0xFA05u << 16) | (5u << 8));
  f.wr(scs::AIRCR, (0x05FAu << 16) | (1u << 2));
  EXPECT_TRUE(f.scs.reset_requested());
}

TEST(Stm32f4SystemControl, IcsrPendsAndReportsSysTickAndPendSv) {
  Fixture f;
  f.wr(scs::ICSR, 1u << 28);
  EXPECT_TRUE(f.nvic.pending(exc::pendsv));
  f.wr(scs::ICSR, 1u << 26);
  const uint32_t icsr = f.rd(scs::ICSR);
  EXPECT_TRUE(icsr & (1u << 26));
  EXPECT_TRUE(icsr & (1u << 28));
  // Equal priorities: the lower exception number (PendSV 14) is pending first.
  EXPECT_EQ((icsr >> 12) & 0x1FFu, static_cast<uint32_t>(exc::pendsv));
  f.wr(scs::ICSR, 1u << 27);
  EXPECT_FALSE(f.nvic.pending(exc::pendsv));
}

TEST(Stm32f4SystemControl, FaultEnablesCpacrAndDemcr) {
  Fixture f;
  f.wr(scs::SHCSR, 1u << 18);
  EXPECT_TRUE(f.nvic.enabled(exc::usage_fault));
  f.wr(scs::CPACR, 0xF << 20);
  EXPECT_EQ(f.rd(scs::CPACR), 0xFu << 20);
  f.wr(scs::DEMCR, scs::kDemcrTrcEna);
  EXPECT_EQ(f.rd(scs::DEMCR), scs::kDemcrTrcEna);
  EXPECT_EQ(f.rd(scs::CPUID), scs::kCpuidCortexM4r0p1);
  EXPECT_EQ(f.rd(scs::CCR), scs::kCcrStkAlign);
}

TEST(Stm32f4SystemControl, CfsrIsWriteOneToClear) {
  Fixture f;
  f.scs.record_fault(scs::kCfsrUndefInstr, true);
  EXPECT_EQ(f.rd(scs::CFSR), scs::kCfsrUndefInstr);
  EXPECT_EQ(f.rd(scs::CFSR + 2, 2), 1u);  // UFSR half-word
  EXPECT_EQ(f.rd(scs::HFSR), scs::kHfsrForced);
  f.wr(scs::CFSR, scs::kCfsrUndefInstr);
  EXPECT_EQ(f.rd(scs::CFSR), 0u);
}

TEST(Stm32f4SystemControl, UnmodelledControlsAreRefused) {
  Fixture f;
  EXPECT_FALSE(f.scs.write(scs::SCR, 4, 1u << 1, f.why));  // SLEEPONEXIT
  EXPECT_FALSE(f.scs.write(scs::CCR, 4, scs::kCcrStkAlign | (1u << 4), f.why));  // DIV_0_TRP
  EXPECT_FALSE(f.scs.write(scs::ACTLR, 4, 1u << 2, f.why));
  EXPECT_FALSE(f.scs.write(scs::FPCCR, 4, 0, f.why));
  uint32_t v;
  EXPECT_FALSE(f.scs.read(0xD40, 4, v, f.why));  // ID_PFR0
}

}  // namespace
