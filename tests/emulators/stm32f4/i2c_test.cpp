// The I2C master against RM0090 27.3.3: the driver sequences of the STM32F4
// port (write, then repeated START and read of 1, 2 and N bytes with the
// ACK/POS/STOP rules), AF on a NACKed address, and the bus timing.
#include "emulators/stm32f4/i2c.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace emulators::stm32f4;
using namespace emulators::stm32f4::i2c;

// A register-file target at 0x68: the first written byte sets the register
// pointer, further writes store and increment, reads return and increment.
// It logs the bus as a logic analyser would.
class RegisterTarget : public I2cBusDevices {
 public:
  uint8_t regs[256] = {};
  std::string log;
  std::vector<uint64_t> times;
  bool address(uint8_t a, bool read, uint64_t t) override {
    times.push_back(t);
    log += std::string("S") + (read ? "R" : "W") + std::to_string(a) + (a == 0x68 ? "+" : "-") + " ";
    first_ = !read;
    return a == 0x68;
  }
  bool write(uint8_t b, uint64_t) override {
    log += "w" + std::to_string(b) + " ";
    if (first_) ptr_ = b;
    else regs[ptr_++] = b;
    first_ = false;
    return true;
  }
  uint8_t read(uint64_t) override { return regs[ptr_++]; }
  void read_acked(bool ack, uint64_t) override { log += ack ? "A " : "N "; }
  void stop(uint64_t t) override {
    times.push_back(t);
    log += "P";
  }

 private:
  uint8_t ptr_ = 0;
  bool first_ = false;
};

struct Bus {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  Nvic nvic;
  I2c i2c{i2c_instance(1), clock, rcc, nvic};
  RegisterTarget target;
  std::string why;
  Bus() {
    EXPECT_TRUE(rcc.write(rcc::APB1ENR, 4, 1u << 21, why)) << why;
    i2c.attach(&target);
    wr(CR2, 16);    // FREQ = 16 MHz
    wr(CCR, 80);    // standard mode: 16 MHz / (2 x 80) = 100 kHz
    wr(TRISE, 17);
    wr(CR1, PE);
    for (int r = 0; r < 256; ++r) target.regs[r] = static_cast<uint8_t>(0xA0 + r);
  }
  uint32_t rd(uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(i2c.read(off, 4, v, why)) << why;
    return v;
  }
  void wr(uint32_t off, uint32_t v) { EXPECT_TRUE(i2c.write(off, 4, v, why)) << why; }
  void cr1_set(uint32_t bits) { wr(CR1, rd(CR1) | bits); }
  void cr1_clear(uint32_t bits) { wr(CR1, rd(CR1) & ~bits); }
  // Polls SR1 as the port does, letting simulated time run to the next bus event.
  uint32_t wait(uint32_t mask) {
    for (int i = 0; i < 100; ++i) {
      const uint32_t s = rd(SR1);
      if (s & AF) return s;
      if ((s & mask) == mask) return s;
      const uint64_t next = i2c.next_event_ps();
      if (next == kNever) return s;
      clock.advance_to_cycle(clock.cycle_at_or_after(next));
    }
    return 0;
  }
  void clear_addr() {
    rd(SR1);
    rd(SR2);
  }
  bool address(uint8_t byte) {
    cr1_set(START);
    if (!(wait(SB) & SB)) return false;
    wr(DR, byte);
    return (wait(ADDR) & ADDR) != 0;
  }
  void wait_stop_done() {
    for (int i = 0; i < 10 && (rd(CR1) & STOP); ++i) clock.advance_to_cycle(clock.cycle_at_or_after(i2c.next_event_ps()));
  }
  // The port's read_regs: write the register, repeated START, read n bytes.
  std::vector<uint8_t> read_regs(uint8_t reg, size_t n) {
    std::vector<uint8_t> rx(n);
    wr(CR1, (rd(CR1) & ~POS) | ACK);
    EXPECT_TRUE(address(0x68 << 1));
    clear_addr();
    EXPECT_TRUE(wait(TXE) & TXE);
    wr(DR, reg);
    EXPECT_TRUE(wait(BTF) & BTF);
    if (n == 2) cr1_set(POS);
    EXPECT_TRUE(address((0x68 << 1) | 1));
    if (n == 1) {
      cr1_clear(ACK);
      clear_addr();
      cr1_set(STOP);
      EXPECT_TRUE(wait(RXNE) & RXNE);
      rx[0] = static_cast<uint8_t>(rd(DR));
    } else if (n == 2) {
      clear_addr();
      cr1_clear(ACK);
      EXPECT_TRUE(wait(BTF) & BTF);
      cr1_set(STOP);
      rx[0] = static_cast<uint8_t>(rd(DR));
      EXPECT_TRUE(wait(RXNE) & RXNE);
      rx[1] = static_cast<uint8_t>(rd(DR));
      cr1_clear(POS);
    } else {
      clear_addr();
      size_t i = 0;
      for (; n - i > 3; ++i) {
        EXPECT_TRUE(wait(RXNE) & RXNE);
        rx[i] = static_cast<uint8_t>(rd(DR));
      }
      EXPECT_TRUE(wait(BTF) & BTF);
      cr1_clear(ACK);
      rx[i++] = static_cast<uint8_t>(rd(DR));
      EXPECT_TRUE(wait(BTF) & BTF);
      cr1_set(STOP);
      rx[i++] = static_cast<uint8_t>(rd(DR));
      EXPECT_TRUE(wait(RXNE) & RXNE);
      rx[i] = static_cast<uint8_t>(rd(DR));
    }
    wait_stop_done();
    return rx;
  }
};

TEST(Stm32f4I2c, ReadOneByteIsNackedThenStopped) {
  Bus b;
  EXPECT_EQ(b.read_regs(0x75, 1), std::vector<uint8_t>{static_cast<uint8_t>(0xA0 + 0x75)});
  EXPECT_EQ(b.target.log, "SW104+ w117 SR104+ N P");
  EXPECT_EQ(b.rd(SR2) & BUSY, 0u);
}

TEST(Stm32f4I2c, ReadTwoBytesWithPosNacksTheSecond) {
  Bus b;
  EXPECT_EQ(b.read_regs(0x10, 2), (std::vector<uint8_t>{0xB0, 0xB1}));
  EXPECT_EQ(b.target.log, "SW104+ w16 SR104+ A N P");
}

TEST(Stm32f4I2c, ReadNBytesNacksOnlyTheLast) {
  Bus b;
  const auto rx = b.read_regs(0x3B, 6);
  ASSERT_EQ(rx.size(), 6u);
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(rx[i], 0xA0 + 0x3B + i);
  EXPECT_EQ(b.target.log, "SW104+ w59 SR104+ A A A A A N P");
}

TEST(Stm32f4I2c, WriteBytesThenStop) {
  Bus b;
  ASSERT_TRUE(b.address(0x68 << 1));
  b.clear_addr();
  for (uint8_t v : {0x6B, 0x01, 0x02}) {
    ASSERT_TRUE(b.wait(TXE) & TXE);
    b.wr(DR, v);
  }
  ASSERT_TRUE(b.wait(BTF) & BTF);
  b.cr1_set(STOP);
  b.wait_stop_done();
  EXPECT_EQ(b.target.log, "SW104+ w107 w1 w2 P");
  EXPECT_EQ(b.target.regs[0x6B], 1);
  EXPECT_EQ(b.target.regs[0x6C], 2);
}

TEST(Stm32f4I2c, ANackedAddressSetsAf) {
  Bus b;
  b.cr1_set(START);
  ASSERT_TRUE(b.wait(SB) & SB);
  b.wr(DR, 0x50 << 1);
  const uint32_t s = b.wait(ADDR);
  EXPECT_TRUE(s & AF);
  EXPECT_FALSE(s & ADDR);
  b.wr(SR1, ~AF & 0xFFFFu);  // rc_w0
  EXPECT_FALSE(b.rd(SR1) & AF);
  b.cr1_set(STOP);
  b.wait_stop_done();
  EXPECT_EQ(b.target.log, "SW80- P");
}

TEST(Stm32f4I2c, NothingAttachedNacksEveryAddress) {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  Nvic nvic;
  I2c i2c{i2c_instance(2), clock, rcc, nvic};
  std::string why;
  ASSERT_TRUE(rcc.write(rcc::APB1ENR, 4, 1u << 22, why));
  ASSERT_TRUE(i2c.write(CR2, 4, 16, why));
  ASSERT_TRUE(i2c.write(CCR, 4, 80, why));
  ASSERT_TRUE(i2c.write(CR1, 4, PE | START, why));
  clock.advance_to_cycle(clock.cycle_at_or_after(i2c.next_event_ps()));
  uint32_t s = 0;
  ASSERT_TRUE(i2c.read(SR1, 4, s, why));
  ASSERT_TRUE(s & SB);
  ASSERT_TRUE(i2c.write(DR, 4, 0x68 << 1, why));
  clock.advance_to_cycle(clock.cycle_at_or_after(i2c.next_event_ps()));
  ASSERT_TRUE(i2c.read(SR1, 4, s, why));
  EXPECT_TRUE(s & AF);
}

TEST(Stm32f4I2c, BusTimingFollowsCcrAndPclk1) {
  Bus b;
  EXPECT_EQ(b.i2c.bit_ps(), 10'000'000u);  // 100 kHz
  const uint64_t t0 = b.clock.now_ps();
  ASSERT_TRUE(b.address(0x68 << 1));
  // START takes one bit time, the address byte nine.
  ASSERT_EQ(b.target.times.size(), 1u);
  EXPECT_EQ(b.target.times[0], t0 + 10u * 10'000'000u);
  b.wr(CCR, (1u << 15) | 14);  // fast mode, DUTY 0: 16 MHz / (3 x 14) = 381 kHz
  EXPECT_EQ(b.i2c.bit_ps(), 3u * 14u * 1'000'000'000'000ull / 16'000'000u);
}

TEST(Stm32f4I2c, EventInterruptLineFollowsSbWithItevten) {
  Bus b;
  b.wr(CR2, 16 | ITEVTEN);
  b.cr1_set(START);
  b.wait(SB);
  EXPECT_TRUE(b.nvic.irq_line(i2c_instance(1).event_irq));
}

TEST(Stm32f4I2c, UnmodelledModesAreRefused) {
  Bus b;
  EXPECT_FALSE(b.i2c.write(CR1, 4, PE | (1u << 1), b.why));  // SMBUS
  EXPECT_FALSE(b.i2c.write(CR2, 4, 16 | (1u << 11), b.why));  // DMAEN
  EXPECT_FALSE(b.i2c.write(CR2, 4, 50, b.why));  // FREQ out of range
  EXPECT_FALSE(b.i2c.write(DR, 4, 1, b.why));  // no phase takes a byte now
  uint32_t v;
  EXPECT_FALSE(b.i2c.read(0x24, 4, v, b.why));
}

}  // namespace
