// SpiChipSelects: GPIO outputs driven low frame an SPI device's
// transactions; a word goes to the one device selected when its last bit
// ends, and every word no device takes is noted.
#include "emulators/stm32f4/spi_chip_selects.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace emulators::stm32f4;

constexpr uint32_t kMaster = (1u << 2) | (1u << 6) | (1u << 8) | (1u << 9);  // MSTR SPE SSI SSM

struct Recorder final : SpiDevice {
  std::vector<std::string> events;
  bool refuse = false;
  void select(uint64_t t_ps) override { events.push_back("select@" + std::to_string(t_ps)); }
  bool exchange(uint16_t mosi, const SpiFormat& f, uint64_t end_ps, uint16_t& miso, std::string& why) override {
    if (refuse) {
      why = "a " + std::to_string(f.bits) + "-bit frame";
      return false;
    }
    events.push_back("word " + std::to_string(mosi) + "@" + std::to_string(end_ps));
    miso = static_cast<uint16_t>(mosi + 1);
    return true;
  }
  void deselect(uint64_t t_ps) override { events.push_back("deselect@" + std::to_string(t_ps)); }
};

struct Fixture {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  Nvic nvic;
  Spi spi{spi_instance(1), clock, rcc, nvic};
  GpioPort port{4, clock, rcc};  // GPIOE
  SpiChipSelects selects{spi};
  Recorder a, b;
  std::string why;
  Fixture() {
    EXPECT_TRUE(rcc.write(rcc::APB2ENR, 4, 1u << 12, why)) << why;
    EXPECT_TRUE(rcc.write(rcc::AHB1ENR, 4, 1u << 4, why)) << why;
    selects.attach(port, 7, &a, "A", clock.now_ps());
    selects.attach(port, 8, &b, "B", clock.now_ps());
    selects.attach(port, 9, nullptr, "nothing", clock.now_ps());
    wr(spi, spi::CR1, kMaster | (2u << 3));  // 16 MHz / 8: 4 us a byte
  }
  void wr(Peripheral& p, uint32_t off, uint32_t v) { EXPECT_TRUE(p.write(off, 4, v, why)) << why; }
  uint32_t rd(Peripheral& p, uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(p.read(off, 4, v, why)) << why;
    return v;
  }
  void later_us(uint64_t us) {
    clock.advance_to_cycle(clock.cycle_at_or_after(clock.now_ps() + us * kPsPerUs));
    spi.advance();
  }
  void bsrr(uint32_t v) { wr(port, gpio::BSRR, v); }
  void outputs(uint32_t pins) {
    uint32_t moder = 0;
    for (int p = 0; p < 16; ++p)
      if (pins & (1u << p)) moder |= 1u << (2 * p);
    wr(port, gpio::MODER, moder);
  }
};

TEST(Stm32f4SpiChipSelects, ALowOutputFramesTheTransaction) {
  Fixture f;
  f.bsrr((1u << 7) | (1u << 8) | (1u << 9));
  f.outputs((1u << 7) | (1u << 8) | (1u << 9));
  EXPECT_TRUE(f.a.events.empty());  // high when they became outputs: nothing selected
  f.later_us(10);
  f.bsrr(1u << (7 + 16));  // CS low at 10 us
  f.wr(f.spi, spi::DR, 0x41);
  f.later_us(5);
  EXPECT_EQ(f.rd(f.spi, spi::DR), 0x42u);  // the device's MISO
  f.bsrr(1u << 7);  // CS high at 15 us
  EXPECT_EQ(f.a.events, (std::vector<std::string>{"select@10000000", "word 65@14000000", "deselect@15000000"}));
  EXPECT_TRUE(f.b.events.empty());
  EXPECT_TRUE(f.selects.notes().empty());
  EXPECT_EQ(f.selects.transactions(), 1u);
  EXPECT_EQ(f.selects.words_served(), 1u);
}

TEST(Stm32f4SpiChipSelects, APinThatIsNotAnOutputSelectsNothing) {
  Fixture f;
  f.bsrr(1u << (7 + 16));  // ODR 0, but still an input
  f.wr(f.spi, spi::DR, 0x41);
  f.later_us(5);
  EXPECT_EQ(f.rd(f.spi, spi::DR), 0xFFu);
  EXPECT_TRUE(f.a.events.empty());
  f.outputs(1u << 7);  // now it drives 0: selected from here
  EXPECT_EQ(f.a.events, (std::vector<std::string>{"select@5000000"}));
  ASSERT_EQ(f.selects.notes().size(), 1u);
  EXPECT_EQ(f.selects.notes()[0].text, "SPI1: a word clocked with no chip select low: MISO reads all ones");
  EXPECT_EQ(f.selects.notes()[0].first_ps, 4'000'000u);
}

TEST(Stm32f4SpiChipSelects, AWordStillShiftingAtTheRisingEdgeIsNotTheDevicesAndIsNoted) {
  Fixture f;
  f.bsrr((1u << 7) | (1u << 8));
  f.outputs((1u << 7) | (1u << 8));
  f.bsrr(1u << (7 + 16));
  f.later_us(1);
  f.wr(f.spi, spi::DR, 0x10);
  f.later_us(1);
  f.bsrr(1u << 7);  // 3 us before the word's last bit
  f.later_us(10);
  EXPECT_EQ(f.rd(f.spi, spi::DR), 0xFFu);
  EXPECT_EQ(f.a.events, (std::vector<std::string>{"select@0", "deselect@2000000"}));
  ASSERT_EQ(f.selects.notes().size(), 1u);
  EXPECT_EQ(f.selects.words_unserved(), 1u);
}

TEST(Stm32f4SpiChipSelects, ContentionNothingBehindAndARefusedFrameAreNoted) {
  Fixture f;
  f.bsrr((1u << 7) | (1u << 8) | (1u << 9));
  f.outputs((1u << 7) | (1u << 8) | (1u << 9));
  f.bsrr((1u << (7 + 16)) | (1u << (8 + 16)));  // two low at once
  f.wr(f.spi, spi::DR, 1);
  f.later_us(5);
  EXPECT_EQ(f.rd(f.spi, spi::DR), 0xFFu);
  f.bsrr((1u << 7) | (1u << 8) | (1u << (9 + 16)));  // the one with nothing behind it
  f.wr(f.spi, spi::DR, 2);
  f.later_us(5);
  EXPECT_EQ(f.rd(f.spi, spi::DR), 0xFFu);
  f.bsrr((1u << 9) | (1u << (7 + 16)));
  f.a.refuse = true;
  f.wr(f.spi, spi::DR, 3);
  f.later_us(5);
  EXPECT_EQ(f.rd(f.spi, spi::DR), 0xFFu);
  ASSERT_EQ(f.selects.notes().size(), 3u);
  EXPECT_EQ(f.selects.notes()[0].text,
            "SPI1: a word clocked with chip selects PE7 (A) and PE8 (B) low at once (contention is not modelled): "
            "no device takes it, MISO reads all ones");
  EXPECT_EQ(f.selects.notes()[1].text,
            "SPI1: a word clocked with chip select PE9 (nothing) low: no device is modelled behind it, MISO reads "
            "all ones");
  EXPECT_EQ(f.selects.notes()[2].text, "SPI1: a word to PE7 (A) refused: a 8-bit frame; MISO reads all ones");
  EXPECT_EQ(f.selects.words_served(), 0u);
  EXPECT_THROW(f.selects.attach(f.port, 7, &f.b, "again", 0), std::invalid_argument);
}

}  // namespace
