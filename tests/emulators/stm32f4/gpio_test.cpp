// GPIO against RM0090 8.4: reset values of ports A and B, BSRR set/reset
// (set wins), IDR from ODR on outputs and from the far side or the pull on
// inputs, and the edge reports of output pins.
#include "emulators/stm32f4/gpio.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace emulators::stm32f4;

struct Fixture {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  GpioPort port{3, clock, rcc};  // GPIOD
  std::vector<PinEdge> edges;
  std::string why;
  Fixture() {
    EXPECT_TRUE(rcc.write(rcc::AHB1ENR, 4, 0x00100000u | (1u << 3), why)) << why;
    port.on_edge([this](const PinEdge& e) { edges.push_back(e); });
  }
  uint32_t rd(uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(port.read(off, 4, v, why)) << why;
    return v;
  }
  void wr(uint32_t off, uint32_t v, unsigned size = 4) { EXPECT_TRUE(port.write(off, size, v, why)) << why; }
};

TEST(Stm32f4Gpio, PortAAndBResetToTheirDebugPinConfiguration) {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  std::string why;
  ASSERT_TRUE(rcc.write(rcc::AHB1ENR, 4, 0x00100003u, why));
  GpioPort a{0, clock, rcc}, b{1, clock, rcc};
  uint32_t v = 0;
  ASSERT_TRUE(a.read(gpio::MODER, 4, v, why));
  EXPECT_EQ(v, 0xA8000000u);
  ASSERT_TRUE(a.read(gpio::PUPDR, 4, v, why));
  EXPECT_EQ(v, 0x64000000u);
  ASSERT_TRUE(b.read(gpio::MODER, 4, v, why));
  EXPECT_EQ(v, 0x00000280u);
  ASSERT_TRUE(b.read(gpio::OSPEEDR, 4, v, why));
  EXPECT_EQ(v, 0x000000C0u);
}

TEST(Stm32f4Gpio, BsrrSetsAndResetsAndSetWins) {
  Fixture f;
  f.wr(gpio::MODER, 1u << 24 | 1u << 26);  // PD12, PD13 outputs
  f.wr(gpio::BSRR, 1u << 12);
  EXPECT_EQ(f.rd(gpio::ODR), 1u << 12);
  f.wr(gpio::BSRR, (1u << (12 + 16)) | (1u << 13));
  EXPECT_EQ(f.rd(gpio::ODR), 1u << 13);
  f.wr(gpio::BSRR, (1u << (13 + 16)) | (1u << 13));  // both: set wins
  EXPECT_EQ(f.rd(gpio::ODR), 1u << 13);
  f.wr(gpio::BSRR + 2, 1u << 13, 2);  // the reset half alone
  EXPECT_EQ(f.rd(gpio::ODR), 0u);
  EXPECT_EQ(f.rd(gpio::BSRR), 0u);  // write-only
}

TEST(Stm32f4Gpio, IdrShowsOutputsFarSideAndPulls) {
  Fixture f;
  f.wr(gpio::MODER, 1u << 0);  // PD0 output, the rest inputs
  f.wr(gpio::PUPDR, 1u << 2 | 2u << 4);  // PD1 pull-up, PD2 pull-down
  f.wr(gpio::ODR, 1u);
  EXPECT_EQ(f.rd(gpio::IDR) & 0xFu, 0x3u);  // PD0 high (output), PD1 pulled up
  f.port.drive_input(2, true);
  f.port.drive_input(1, false);
  EXPECT_EQ(f.rd(gpio::IDR) & 0xFu, 0x5u);
  f.port.release_input(1);
  EXPECT_EQ(f.rd(gpio::IDR) & 0xFu, 0x7u);
}

TEST(Stm32f4Gpio, OutputEdgesAreReportedWithTheirTime) {
  Fixture f;
  f.wr(gpio::BSRR, 1u << 5);  // ODR set while still an input: no edge yet
  EXPECT_TRUE(f.edges.empty());
  f.clock.add_cycles(16);  // 1 us
  f.wr(gpio::MODER, 1u << 10);  // PD5 output: drives its ODR high
  ASSERT_EQ(f.edges.size(), 1u);
  EXPECT_EQ(f.edges[0].port, 3);
  EXPECT_EQ(f.edges[0].pin, 5);
  EXPECT_TRUE(f.edges[0].level);
  EXPECT_EQ(f.edges[0].time_ps, 1'000'000u);
  f.wr(gpio::BSRR, 1u << 21);
  ASSERT_EQ(f.edges.size(), 2u);
  EXPECT_FALSE(f.edges[1].level);
  f.wr(gpio::BSRR, 1u << 21);  // no change, no edge
  EXPECT_EQ(f.edges.size(), 2u);
}

TEST(Stm32f4Gpio, LckrIsRefusedAndClockOffIsNoted) {
  Fixture f;
  EXPECT_FALSE(f.port.write(gpio::LCKR, 4, 1u << 16, f.why));
  EXPECT_NE(f.why.find("LCKR"), std::string::npos);
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  GpioPort e{4, clock, rcc};
  std::string why;
  EXPECT_TRUE(e.write(gpio::BSRR, 4, 1u, why));
  EXPECT_NE(why.find("clock off"), std::string::npos);
  EXPECT_EQ(e.output_levels(), 0u);
}

}  // namespace
