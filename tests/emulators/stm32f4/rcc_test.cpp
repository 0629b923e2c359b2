// RCC, FLASH and PWR against RM0090 7.3 / 3.9 / 5.4: reset values, ready
// flags following the enables, SWS following SW once the source is ready,
// the clock tree from PLLCFGR and the bus prescalers.
#include "emulators/stm32f4/rcc.hpp"

#include <gtest/gtest.h>

namespace {

using namespace emulators::stm32f4;

struct Fixture {
  Rcc rcc{8'000'000};
  std::string why;
  uint32_t rd(uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(rcc.read(off, 4, v, why)) << why;
    return v;
  }
  bool wr(uint32_t off, uint32_t v) { return rcc.write(off, 4, v, why); }
};

TEST(Stm32f4Rcc, ResetValuesAreRm0090s) {
  Fixture f;
  EXPECT_EQ(f.rd(rcc::CR), 0x00000083u);
  EXPECT_EQ(f.rd(rcc::PLLCFGR), 0x24003010u);
  EXPECT_EQ(f.rd(rcc::CFGR), 0u);
  EXPECT_EQ(f.rd(rcc::AHB1ENR), 0x00100000u);
  EXPECT_EQ(f.rd(rcc::CSR), 0x0E000000u);
  EXPECT_EQ(f.rcc.clocks().hclk, 16'000'000u);
}

TEST(Stm32f4Rcc, ReadyFlagsFollowTheEnables) {
  Fixture f;
  ASSERT_TRUE(f.wr(rcc::CR, f.rd(rcc::CR) | (1u << 16)));
  EXPECT_TRUE(f.rd(rcc::CR) & (1u << 17));  // HSERDY
  ASSERT_TRUE(f.wr(rcc::CR, f.rd(rcc::CR) & ~(1u << 16)));
  EXPECT_FALSE(f.rd(rcc::CR) & (1u << 17));
}

TEST(Stm32f4Rcc, SwsFollowsSwOnlyWhenTheSourceIsReady) {
  Fixture f;
  ASSERT_TRUE(f.wr(rcc::CFGR, 1));  // HSE, not on yet
  EXPECT_EQ((f.rd(rcc::CFGR) >> 2) & 3u, 0u);
  ASSERT_TRUE(f.wr(rcc::CR, f.rd(rcc::CR) | (1u << 16)));
  EXPECT_EQ((f.rd(rcc::CFGR) >> 2) & 3u, 1u);  // switched once HSE became ready
  EXPECT_EQ(f.rcc.clocks().sysclk, 8'000'000u);
  // HSE in use cannot be switched off.
  ASSERT_TRUE(f.wr(rcc::CR, f.rd(rcc::CR) & ~(1u << 16)));
  EXPECT_TRUE(f.rd(rcc::CR) & (1u << 16));
}

TEST(Stm32f4Rcc, The168MHzTreeFromHse) {
  Fixture f;
  int changes = 0;
  uint32_t last_hclk = 0;
  f.rcc.on_clock_change([&](const ClockTreeHz& t) {
    ++changes;
    last_hclk = t.hclk;
  });
  ASSERT_TRUE(f.wr(rcc::CR, f.rd(rcc::CR) | (1u << 16)));
  // M = 8, N = 336, P = 2 (bits 00), Q = 7, source HSE: 8 / 8 * 336 / 2 = 168 MHz.
  ASSERT_TRUE(f.wr(rcc::PLLCFGR, 8u | (336u << 6) | (0u << 16) | (1u << 22) | (7u << 24))) << f.why;
  ASSERT_TRUE(f.wr(rcc::CR, f.rd(rcc::CR) | (1u << 24))) << f.why;
  EXPECT_TRUE(f.rd(rcc::CR) & (1u << 25));  // PLLRDY
  // AHB /1, APB1 /4 (101), APB2 /2 (100), SW = PLL.
  ASSERT_TRUE(f.wr(rcc::CFGR, (5u << 10) | (4u << 13) | 2u)) << f.why;
  EXPECT_EQ((f.rd(rcc::CFGR) >> 2) & 3u, 2u);
  const ClockTreeHz& t = f.rcc.clocks();
  EXPECT_EQ(t.sysclk, 168'000'000u);
  EXPECT_EQ(t.hclk, 168'000'000u);
  EXPECT_EQ(t.pclk1, 42'000'000u);
  EXPECT_EQ(t.pclk2, 84'000'000u);
  EXPECT_EQ(t.tim_apb1, 84'000'000u);  // x2 when the APB divider is not 1
  EXPECT_EQ(t.tim_apb2, 168'000'000u);
  EXPECT_EQ(last_hclk, 168'000'000u);
  EXPECT_GE(changes, 1);
}

TEST(Stm32f4Rcc, AhbPrescalerDividesHclk) {
  Fixture f;
  ASSERT_TRUE(f.wr(rcc::CFGR, 0x9u << 4));  // HPRE 1001: /4
  EXPECT_EQ(f.rcc.clocks().hclk, 4'000'000u);
  ASSERT_TRUE(f.wr(rcc::CFGR, 0xCu << 4));  // 1100: /64
  EXPECT_EQ(f.rcc.clocks().hclk, 250'000u);
}

TEST(Stm32f4Rcc, APllOutsideItsRangesIsRefused) {
  Fixture f;
  ASSERT_TRUE(f.wr(rcc::PLLCFGR, 2u | (400u << 6)));  // HSI / 2 = 8 MHz VCO input: out of range
  EXPECT_FALSE(f.wr(rcc::CR, f.rd(rcc::CR) | (1u << 24)));
  EXPECT_NE(f.why.find("PLLON"), std::string::npos) << f.why;
}

TEST(Stm32f4Rcc, PllcfgrWhileThePllRunsIsRefused) {
  Fixture f;
  ASSERT_TRUE(f.wr(rcc::CR, f.rd(rcc::CR) | (1u << 24))) << f.why;  // reset PLLCFGR is valid: 16/16*192/2
  EXPECT_FALSE(f.wr(rcc::PLLCFGR, 0x24003010u));
}

TEST(Stm32f4Rcc, UnmodelledBitsAndRegistersAreRefused) {
  Fixture f;
  EXPECT_FALSE(f.wr(rcc::CR, f.rd(rcc::CR) | (1u << 19)));  // CSSON
  EXPECT_NE(f.why.find("RCC_CR"), std::string::npos);
  EXPECT_FALSE(f.wr(rcc::APB1RSTR, 1u << 21));  // peripheral reset
  EXPECT_FALSE(f.wr(rcc::CFGR, 1u << 21));      // MCO1
  uint32_t v;
  EXPECT_FALSE(f.rcc.read(0x88, 4, v, f.why));
  EXPECT_FALSE(f.rcc.read(rcc::CR, 2, v, f.why));  // half-word access
}

TEST(Stm32f4Rcc, EnableBitsGateTheirPeripherals) {
  Fixture f;
  EXPECT_FALSE(f.rcc.clock_enabled(rcc::Bus::apb2, 1u << 4));
  ASSERT_TRUE(f.wr(rcc::APB2ENR, 1u << 4));
  EXPECT_TRUE(f.rcc.clock_enabled(rcc::Bus::apb2, 1u << 4));
}

TEST(Stm32f4FlashInterface, LatencyIsKeptProgrammingIsRefused) {
  FlashInterface fl;
  std::string why;
  ASSERT_TRUE(fl.write(0x00, 4, 0x705, why)) << why;
  EXPECT_EQ(fl.latency_wait_states(), 5u);
  EXPECT_FALSE(fl.write(0x04, 4, 0x45670123u, why));  // KEYR
  EXPECT_NE(why.find("flash programming"), std::string::npos);
}

TEST(Stm32f4Pwr, VosIsKeptAndReady) {
  Pwr p;
  std::string why;
  uint32_t v = 0;
  ASSERT_TRUE(p.read(0x04, 4, v, why));
  EXPECT_TRUE(v & (1u << 14));  // VOSRDY
  EXPECT_TRUE(p.write(0x00, 4, 1u << 14, why)) << why;
  EXPECT_FALSE(p.write(0x00, 4, 1u << 1, why));  // PDDS: low-power modes not modelled
}

}  // namespace
