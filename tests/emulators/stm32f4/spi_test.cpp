// SPI master against RM0090 28.3.3 / 28.4: TXE at once when the shift
// register is free, RXNE after 8 (or 16) SCK periods at PCLK / 2^(BR+1),
// OVR when RXNE was still set, BSY, refused modes.
#include "emulators/stm32f4/spi.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace emulators::stm32f4;

constexpr uint32_t kMaster = (1u << 2) | (1u << 6) | (1u << 8) | (1u << 9);  // MSTR SPE SSI SSM

struct Fixture {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  Nvic nvic;
  Spi spi{spi_instance(1), clock, rcc, nvic};
  std::vector<uint16_t> mosi;
  std::string why;
  Fixture() {
    EXPECT_TRUE(rcc.write(rcc::APB2ENR, 4, 1u << 12, why)) << why;
    spi.attach([this](uint16_t w, uint64_t) {
      mosi.push_back(w);
      return static_cast<uint16_t>(w ^ 0xFF);
    });
  }
  uint32_t rd(uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(spi.read(off, 4, v, why)) << why;
    return v;
  }
  void wr(uint32_t off, uint32_t v) { EXPECT_TRUE(spi.write(off, 4, v, why)) << why; }
  void later_ps(uint64_t ps) {
    clock.advance_to_cycle(clock.cycle_at_or_after(clock.now_ps() + ps));
    spi.advance();
  }
};

TEST(Stm32f4Spi, AByteTakesEightSckPeriods) {
  Fixture f;
  f.wr(spi::CR1, kMaster | (2u << 3));  // BR = 2: 16 MHz / 8 = 2 MHz
  EXPECT_EQ(f.spi.sck_hz(), 2'000'000u);
  f.wr(spi::DR, 0x5A);
  EXPECT_EQ(f.rd(spi::SR) & (spi::TXE | spi::BSY | spi::RXNE), spi::TXE | spi::BSY);
  f.later_ps(4'000'000 - 1'000'000);  // 3 us: not done
  EXPECT_FALSE(f.rd(spi::SR) & spi::RXNE);
  f.later_ps(1'000'000);  // 4 us = 8 bits at 2 MHz
  EXPECT_EQ(f.rd(spi::SR) & (spi::RXNE | spi::BSY), spi::RXNE);
  EXPECT_EQ(f.rd(spi::DR), 0xA5u);
  ASSERT_EQ(f.mosi.size(), 1u);
  EXPECT_EQ(f.mosi[0], 0x5A);
}

TEST(Stm32f4Spi, AnUnreadWordOverruns) {
  Fixture f;
  f.wr(spi::CR1, kMaster);
  f.wr(spi::DR, 1);
  f.later_ps(10'000'000);
  f.wr(spi::DR, 2);
  f.later_ps(10'000'000);
  EXPECT_TRUE(f.rd(spi::SR) & spi::OVR);
  EXPECT_EQ(f.rd(spi::DR), 0xFEu);  // the first word stays
}

TEST(Stm32f4Spi, NoFarSideReadsAllOnes) {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  Nvic nvic;
  Spi spi{spi_instance(1), clock, rcc, nvic};
  std::string why;
  ASSERT_TRUE(rcc.write(rcc::APB2ENR, 4, 1u << 12, why));
  ASSERT_TRUE(spi.write(spi::CR1, 4, kMaster, why));
  ASSERT_TRUE(spi.write(spi::DR, 4, 0, why));
  clock.add_cycles(1000);
  spi.advance();
  uint32_t v = 0;
  ASSERT_TRUE(spi.read(spi::DR, 4, v, why));
  EXPECT_EQ(v, 0xFFu);
}

TEST(Stm32f4Spi, SlaveModeCrcAndDmaAreRefused) {
  Fixture f;
  EXPECT_FALSE(f.spi.write(spi::CR1, 4, (1u << 6), f.why));  // SPE without MSTR
  EXPECT_FALSE(f.spi.write(spi::CR1, 4, kMaster | (1u << 13), f.why));  // CRCEN
  EXPECT_FALSE(f.spi.write(spi::CR2, 4, 1u << 1, f.why));  // TXDMAEN
  EXPECT_FALSE(f.spi.write(spi::DR, 4, 0, f.why));  // SPE = 0
}

}  // namespace
