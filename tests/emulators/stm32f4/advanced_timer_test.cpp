// TIM1 PWM against RM0090 17.3: period (ARR + 1) / (TIMxCLK / (PSC + 1)),
// PWM mode 1 pulse CCR ticks, preloaded CCR taking effect at the next
// update event, outputs gated by CCxE and MOE, CNT following time.
#include "emulators/stm32f4/advanced_timer.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace emulators::stm32f4;
using namespace emulators::stm32f4::tim;

struct Fixture {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};  // TIM1 clock = PCLK2 = 16 MHz (APB2 divider 1)
  AdvancedTimer t{clock, rcc};
  std::vector<PwmOutput> seen;
  std::string why;
  Fixture() {
    EXPECT_TRUE(rcc.write(rcc::APB2ENR, 4, 1u, why)) << why;
    t.on_output([this](const PwmOutput& o) { seen.push_back(o); });
  }
  void wr(uint32_t off, uint32_t v) { EXPECT_TRUE(t.write(off, 4, v, why)) << why; }
  uint32_t rd(uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(t.read(off, 4, v, why)) << why;
    return v;
  }
  // The port's Tim1Pwm::configure at 400 Hz with 1 us ticks: PSC 15, ARR 2499.
  void configure() {
    wr(CR1, 0);
    wr(PSC, 15);
    wr(ARR, 2499);
    for (int c = 0; c < 4; ++c) wr(CCR1 + 4u * static_cast<uint32_t>(c), 1000);
    const uint32_t pwm1_preload = (6u << 4) | (1u << 3);
    wr(CCMR1, pwm1_preload | pwm1_preload << 8);
    wr(CCMR2, pwm1_preload | pwm1_preload << 8);
    wr(CCER, 0x1111);
    wr(BDTR, MOE);
    wr(EGR, UG);
    wr(CR1, ARPE | CEN);
  }
};

constexpr uint64_t kUs = 1'000'000;

TEST(Stm32f4Tim1, PwmPulseAndPeriodFromPscArrCcr) {
  Fixture f;
  f.configure();
  const PwmOutput o = f.t.output(2);
  EXPECT_TRUE(o.driven);
  EXPECT_EQ(o.period_ps, 2500 * kUs);
  EXPECT_EQ(o.high_ps, 1000 * kUs);
  ASSERT_FALSE(f.seen.empty());
  EXPECT_EQ(f.seen.back().channel, 4);
}

TEST(Stm32f4Tim1, APreloadedPulseTakesEffectAtTheNextUpdate) {
  Fixture f;
  f.configure();
  f.clock.add_cycles(16 * 100);  // 100 us into the period
  f.wr(CCR1 + 4, 1500);
  EXPECT_EQ(f.t.output(2).high_ps, 1000 * kUs);  // still the shadow value
  EXPECT_EQ(f.t.next_event_ps(), 2500 * kUs);
  f.clock.advance_to_cycle(f.clock.cycle_at_or_after(2500 * kUs));
  f.t.advance();
  const PwmOutput o = f.t.output(2);
  EXPECT_EQ(o.high_ps, 1500 * kUs);
  EXPECT_EQ(o.from_ps, 2500 * kUs);
  EXPECT_EQ(f.seen.back().channel, 2);
  EXPECT_EQ(f.seen.back().high_ps, 1500 * kUs);
}

TEST(Stm32f4Tim1, OutputsNeedCcxeAndMoe) {
  Fixture f;
  f.configure();
  f.wr(BDTR, 0);
  EXPECT_FALSE(f.t.output(1).driven);
  EXPECT_EQ(f.t.output(1).high_ps, 0u);
  f.wr(BDTR, MOE);
  f.wr(CCER, 0x0001);
  EXPECT_TRUE(f.t.output(1).driven);
  EXPECT_FALSE(f.t.output(3).driven);
}

TEST(Stm32f4Tim1, ActiveLowPolarityInvertsThePulse) {
  Fixture f;
  f.configure();
  f.wr(CCER, 0x1113);  // CC1P
  EXPECT_EQ(f.t.output(1).high_ps, 1500 * kUs);
}

TEST(Stm32f4Tim1, CounterFollowsTime) {
  Fixture f;
  f.configure();
  f.clock.add_cycles(16 * 300);
  EXPECT_EQ(f.rd(CNT), 300u);
  f.clock.add_cycles(16 * 2500);
  EXPECT_EQ(f.rd(CNT), 300u);  // one period later
}

TEST(Stm32f4Tim1, UnmodelledFeaturesAreRefused) {
  Fixture f;
  EXPECT_FALSE(f.t.write(CR1, 4, CEN | (1u << 4), f.why));  // DIR: down counting
  EXPECT_FALSE(f.t.write(DIER, 4, 1u, f.why));              // UIE
  EXPECT_FALSE(f.t.write(CCER, 4, 0x4, f.why));             // CC1NE
  EXPECT_FALSE(f.t.write(BDTR, 4, MOE | 0x20, f.why));      // dead time
  EXPECT_FALSE(f.t.write(CCMR1, 4, 1u, f.why));             // input capture
  uint32_t v;
  EXPECT_FALSE(f.t.read(SR, 4, v, f.why));
}

}  // namespace
