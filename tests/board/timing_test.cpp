// Register values of hal/stm32f4/timing.hpp against RM0090's formulas and
// worked examples, and against the values ST's reference designs use.
#include "hal/stm32f4/timing.hpp"

#include <gtest/gtest.h>

namespace t = hal::stm32f4::timing;

TEST(Stm32f4UsartBaud, MatchesRm0090TableAt42And84MHz) {
  // RM0090 table 136 (fPCLK = 42 MHz, 115.2 kbit/s): USARTDIV 22.8125 -> 0x16D.
  const t::UsartBaud a = t::usart_baud(42'000'000, 115'200);
  ASSERT_TRUE(a.ok);
  EXPECT_EQ(a.brr, 0x16D);
  EXPECT_EQ(a.actual_baud, 115'068u);
  EXPECT_EQ(a.error_ppm, 1'145u);  // 0.11 %
  const t::UsartBaud b = t::usart_baud(84'000'000, 115'200);
  ASSERT_TRUE(b.ok);
  EXPECT_EQ(b.brr, 729);  // 45 + 9/16
  EXPECT_EQ(b.actual_baud, 115'226u);
}

TEST(Stm32f4UsartBaud, RejectsUnreachableRates) {
  EXPECT_FALSE(t::usart_baud(16'000'000, 0).ok);
  EXPECT_FALSE(t::usart_baud(16'000'000, 2'000'000).ok);  // USARTDIV < 1
  EXPECT_FALSE(t::usart_baud(1'000'000, 57'600).ok);      // 2.1 % off
  EXPECT_FALSE(t::usart_baud(84'000'000, 1'000).ok);      // BRR > 0xFFFF
}

TEST(Stm32f4I2cTiming, StandardModeAt42MHz) {
  const t::I2cTiming s = t::i2c_timing(42'000'000, 100'000);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.freq_mhz, 42u);
  EXPECT_EQ(s.ccr, 210u);    // 42 MHz / (2 * 100 kHz)
  EXPECT_EQ(s.trise, 43u);   // 1000 ns / 23.8 ns + 1
  EXPECT_EQ(s.actual_hz, 100'000u);
}

TEST(Stm32f4I2cTiming, FastModeRoundsCcrUpNeverFaster) {
  const t::I2cTiming f = t::i2c_timing(42'000'000, 400'000);
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.ccr, 0x8000u | 35u);  // F/S set, DUTY 0: 42 MHz / (3 * 35) = 400 kHz
  EXPECT_EQ(f.trise, 13u);          // 300 ns * 42 MHz = 12.6 -> 12 + 1
  EXPECT_EQ(f.actual_hz, 400'000u);
  const t::I2cTiming h = t::i2c_timing(16'000'000, 400'000);  // HSI fallback
  ASSERT_TRUE(h.ok);
  EXPECT_EQ(h.ccr & 0xFFFu, 14u);  // ceil(13.33)
  EXPECT_LE(h.actual_hz, 400'000u);
  EXPECT_GT(h.actual_hz, 370'000u);
}

TEST(Stm32f4I2cTiming, RejectsOutOfRange) {
  EXPECT_FALSE(t::i2c_timing(42'000'000, 1'000'000).ok);  // beyond fast mode
  EXPECT_FALSE(t::i2c_timing(3'000'000, 400'000).ok);     // FREQ < 4 MHz in fast mode
  EXPECT_FALSE(t::i2c_timing(1'000'000, 100'000).ok);     // FREQ < 2 MHz
  EXPECT_FALSE(t::i2c_timing(42'000'000, 0).ok);
}

TEST(Stm32f4SpiPrescaler, FastestNotAboveLimit) {
  const t::SpiPrescaler a = t::spi_prescaler(84'000'000, 10'000'000);
  ASSERT_TRUE(a.ok);
  EXPECT_EQ(a.br, 3u);  // /16
  EXPECT_EQ(a.actual_hz, 5'250'000u);
  const t::SpiPrescaler b = t::spi_prescaler(42'000'000, 21'000'000);
  ASSERT_TRUE(b.ok);
  EXPECT_EQ(b.br, 0u);
  EXPECT_FALSE(t::spi_prescaler(84'000'000, 100'000).ok);  // /256 is still 328 kHz
}

TEST(Stm32f4PwmTiming, EscRatesGiveMicrosecondTicks) {
  const t::PwmTiming a = t::pwm_timing(168'000'000, 400);
  ASSERT_TRUE(a.ok);
  EXPECT_EQ(a.psc, 167u);
  EXPECT_EQ(a.arr, 2499u);
  EXPECT_EQ(a.period_us, 2500u);
  EXPECT_EQ(a.actual_rate_mhz, 400'000u);
  const t::PwmTiming b = t::pwm_timing(168'000'000, 490);
  ASSERT_TRUE(b.ok);
  EXPECT_EQ(b.period_us, 2040u);
  EXPECT_EQ(b.actual_rate_mhz, 490'196u);
  const t::PwmTiming h = t::pwm_timing(16'000'000, 50);
  ASSERT_TRUE(h.ok);
  EXPECT_EQ(h.psc, 15u);
  EXPECT_EQ(h.arr, 19'999u);
}

TEST(Stm32f4PwmTiming, RejectsWhatA16BitCounterCannotDo) {
  EXPECT_FALSE(t::pwm_timing(168'000'000, 10).ok);         // 100 ms > 65536 us
  EXPECT_FALSE(t::pwm_timing(168'000'000, 1'000'000).ok);  // one tick per frame
  EXPECT_FALSE(t::pwm_timing(16'500'000, 400).ok);         // no whole-MHz prescaler
  EXPECT_FALSE(t::pwm_timing(168'000'000, 0).ok);
}

TEST(Stm32f4CanTiming, OneMbitAt42MHzIsStsReferenceSplit) {
  const t::CanTiming c = t::can_timing(42'000'000, 1'000'000);
  ASSERT_TRUE(c.ok);
  EXPECT_EQ(c.prescaler, 3u);
  EXPECT_EQ(c.quanta, 14u);
  EXPECT_EQ(c.ts1, 11u);
  EXPECT_EQ(c.ts2, 2u);
  EXPECT_EQ(c.btr, 0x001A0002u);
  EXPECT_EQ(c.sample_point_permille, 857u);
}

TEST(Stm32f4CanTiming, EveryResultGivesTheExactBitRate) {
  for (uint32_t pclk : {16'000'000u, 42'000'000u, 48'000'000u}) {
    for (uint32_t rate : {125'000u, 250'000u, 500'000u, 1'000'000u}) {
      const t::CanTiming c = t::can_timing(pclk, rate);
      ASSERT_TRUE(c.ok) << pclk << " " << rate;
      EXPECT_EQ(pclk / (c.prescaler * c.quanta), rate);
      EXPECT_EQ(pclk % (c.prescaler * c.quanta), 0u);
      EXPECT_EQ(1 + c.ts1 + c.ts2, c.quanta);
      EXPECT_GE(c.sample_point_permille, 750u);
      EXPECT_LE(c.sample_point_permille, 900u);
    }
  }
  EXPECT_FALSE(t::can_timing(42'000'000, 0).ok);
  EXPECT_FALSE(t::can_timing(42'000'000, 2'000'000).ok);  // classic CAN stops at 1 Mbit/s
  EXPECT_FALSE(t::can_timing(42'000'000, 333'333).ok);    // no exact prescaler
}

TEST(Stm32f4Pll, DiscoveryCrystalTo168MHz) {
  const t::PllResult p = t::pll(8'000'000, {4, 168, 2, 7});
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.sysclk_hz, 168'000'000u);
  EXPECT_EQ(p.usb_hz, 48'000'000u);
  EXPECT_EQ(p.pllcfgr, 4u | (168u << 6) | (0u << 16) | (7u << 24));
  EXPECT_EQ(t::pll(16'000'000, {8, 168, 4, 7}).pllcfgr >> 16 & 3u, 1u);  // P = 4 -> 01
}

TEST(Stm32f4Pll, RejectsOutOfSpec) {
  EXPECT_FALSE(t::pll(8'000'000, {2, 168, 2, 7}).ok);   // VCO input 4 MHz
  EXPECT_FALSE(t::pll(8'000'000, {4, 168, 3, 7}).ok);   // P must be 2, 4, 6, 8
  EXPECT_FALSE(t::pll(8'000'000, {4, 180, 2, 7}).ok);   // 180 MHz > 168
  EXPECT_FALSE(t::pll(8'000'000, {4, 40, 2, 7}).ok);    // N < 50
  EXPECT_FALSE(t::pll(8'000'000, {4, 168, 2, 1}).ok);   // Q < 2
}

TEST(Stm32f4Buses, PrescalerCodesTimerClocksWaitStates) {
  EXPECT_EQ(t::ppre_bits(1), 0b000u);
  EXPECT_EQ(t::ppre_bits(2), 0b100u);
  EXPECT_EQ(t::ppre_bits(4), 0b101u);
  EXPECT_EQ(t::ppre_bits(16), 0b111u);
  EXPECT_EQ(t::ppre_bits(3), 0xFFFFFFFFu);
  EXPECT_EQ(t::timer_clock_hz(168'000'000, 2), 168'000'000u);
  EXPECT_EQ(t::timer_clock_hz(168'000'000, 4), 84'000'000u);
  EXPECT_EQ(t::timer_clock_hz(16'000'000, 1), 16'000'000u);
  EXPECT_EQ(t::flash_wait_states(168'000'000), 5u);  // RM0090 table 10
  EXPECT_EQ(t::flash_wait_states(30'000'000), 0u);
  EXPECT_EQ(t::flash_wait_states(30'000'001), 1u);
  EXPECT_EQ(t::flash_wait_states(16'000'000), 0u);
}
