// USART against RM0090 30.3 / 30.6: TXE/TC through the transmit sequence
// (idle frame after TE, frames back to back), frame time from BRR and the
// APB clock, RXNE/ORE on reception, the interrupt line, refused features.
#include "emulators/stm32f4/usart.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace emulators::stm32f4;

struct Fixture {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  Nvic nvic;
  Usart u{usart_instance(2), clock, rcc, nvic};  // APB1 at 16 MHz
  std::vector<TxByte> sent;
  std::string why;
  Fixture() {
    EXPECT_TRUE(rcc.write(rcc::APB1ENR, 4, 1u << 17, why)) << why;
    u.on_tx([this](const TxByte& b) { sent.push_back(b); });
  }
  uint32_t rd(uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(u.read(off, 4, v, why)) << why;
    return v;
  }
  void wr(uint32_t off, uint32_t v) { EXPECT_TRUE(u.write(off, 4, v, why)) << why; }
  void at_ps(uint64_t ps) {
    clock.advance_to_cycle(clock.cycle_at_or_after(ps));
    u.advance();
  }
  // 115200 baud at 16 MHz: BRR = 16e6 / 115200 = 138.9 -> 139 (0x8B).
  void setup_115200() {
    wr(usart::BRR, 139);
    wr(usart::CR1, usart::CR1_UE | usart::CR1_TE | usart::CR1_RE);
  }
};

constexpr uint64_t kFramePs = 10ull * 139 * 1'000'000'000'000ull / 16'000'000;  // 10 bits of 139 clocks

TEST(Stm32f4Usart, ResetStateHasTxeAndTc) {
  Fixture f;
  EXPECT_EQ(f.rd(usart::SR), usart::TXE | usart::TC);
}

TEST(Stm32f4Usart, BaudFromBrrAndTheApbClock) {
  Fixture f;
  f.setup_115200();
  EXPECT_EQ(f.u.baud(), 16'000'000u / 139);
  EXPECT_EQ(f.u.frame_ps(), kFramePs);
  f.wr(usart::CR1, usart::CR1_UE | usart::CR1_OVER8);
  f.wr(usart::BRR, (17u << 4) | 3u);  // OVER8: USARTDIV = 17 + 3/8 -> 8 x 17.375 = 139 clocks per bit
  EXPECT_EQ(f.u.baud(), 16'000'000u / 139);
}

TEST(Stm32f4Usart, TransmitSequenceTxeThenTc) {
  Fixture f;
  f.setup_115200();
  const uint64_t t0 = f.clock.now_ps();
  f.wr(usart::DR, 'A');
  // The shift register was free: TDR moved at once, TXE is set again, TC is not.
  EXPECT_EQ(f.rd(usart::SR) & (usart::TXE | usart::TC), usart::TXE);
  f.wr(usart::DR, 'B');
  EXPECT_EQ(f.rd(usart::SR) & usart::TXE, 0u);  // B waits in TDR
  // TE sends an idle frame first: A ends two frames after TE.
  f.at_ps(t0 + 2 * kFramePs - 62'500);  // one cycle (16 MHz) before
  EXPECT_TRUE(f.sent.empty());
  f.at_ps(t0 + 2 * kFramePs);
  ASSERT_EQ(f.sent.size(), 1u);
  EXPECT_EQ(f.sent[0].byte, 'A');
  EXPECT_EQ(f.sent[0].end_ps, t0 + 2 * kFramePs);
  EXPECT_TRUE(f.rd(usart::SR) & usart::TXE);  // B moved to the shift register
  EXPECT_FALSE(f.rd(usart::SR) & usart::TC);
  f.at_ps(t0 + 3 * kFramePs);
  ASSERT_EQ(f.sent.size(), 2u);
  EXPECT_EQ(f.sent[1].byte, 'B');
  EXPECT_EQ(f.sent[1].end_ps, t0 + 3 * kFramePs);  // back to back
  EXPECT_TRUE(f.rd(usart::SR) & usart::TC);
  EXPECT_EQ(f.u.stats().tx_bytes, 2u);
}

TEST(Stm32f4Usart, TcClearsByWritingZero) {
  Fixture f;
  f.wr(usart::SR, ~usart::TC);
  EXPECT_EQ(f.rd(usart::SR) & usart::TC, 0u);
}

TEST(Stm32f4Usart, TwoStopBitsAndNineDataBitsLengthenTheFrame) {
  Fixture f;
  f.setup_115200();
  f.wr(usart::CR2, 2u << 12);  // 2 stop bits
  f.wr(usart::CR1, usart::CR1_UE | usart::CR1_TE | usart::CR1_M);
  EXPECT_EQ(f.u.frame_ps(), 12ull * 139 * 1'000'000'000'000ull / 16'000'000);
}

TEST(Stm32f4Usart, ReceivedBytesSetRxneAndASecondOneOverruns) {
  Fixture f;
  f.setup_115200();
  const uint8_t bytes[2] = {'x', 'y'};
  const uint64_t t0 = f.clock.now_ps();
  f.u.receive(bytes, 2);
  EXPECT_EQ(f.u.next_event_ps(), t0 + kFramePs);
  f.at_ps(t0 + kFramePs);
  EXPECT_TRUE(f.rd(usart::SR) & usart::RXNE);
  f.at_ps(t0 + 2 * kFramePs);
  const uint32_t sr = f.rd(usart::SR);
  EXPECT_TRUE(sr & usart::ORE);
  EXPECT_EQ(f.rd(usart::DR), uint32_t{'x'});  // y was lost
  EXPECT_EQ(f.rd(usart::SR) & (usart::RXNE | usart::ORE), 0u);  // SR then DR cleared ORE
  EXPECT_EQ(f.u.stats().rx_bytes, 1u);
  EXPECT_EQ(f.u.stats().rx_overruns, 1u);
}

TEST(Stm32f4Usart, ErrorFlagsTheFarSideGivesComeWithRxneAndClearOnSrThenDr) {
  Fixture f;
  f.setup_115200();
  const uint8_t bad = 0x00, noisy = 'n', clean = 'c';
  const uint64_t t0 = f.clock.now_ps();
  f.u.receive(&bad, 1, usart::FE);
  f.at_ps(t0 + kFramePs);
  EXPECT_EQ(f.rd(usart::SR) & (usart::RXNE | usart::FE | usart::NF | usart::PE), usart::RXNE | usart::FE);
  EXPECT_EQ(f.rd(usart::DR), 0u);  // DR holds the byte as sampled, FE set
  EXPECT_EQ(f.rd(usart::SR) & (usart::RXNE | usart::FE), 0u);

  f.u.receive(&noisy, 1, usart::NF | usart::TXE);  // only PE, FE and NF are taken
  f.at_ps(t0 + 2 * kFramePs + 1);
  EXPECT_EQ(f.rd(usart::SR) & (usart::RXNE | usart::FE | usart::NF), usart::RXNE | usart::NF);
  EXPECT_EQ(f.rd(usart::DR), uint32_t{'n'});

  f.u.receive(&clean, 1);
  f.at_ps(t0 + 3 * kFramePs + 2);
  EXPECT_EQ(f.rd(usart::SR) & (usart::RXNE | usart::FE | usart::NF | usart::PE), usart::RXNE);
  EXPECT_EQ(f.rd(usart::DR), uint32_t{'c'});
}

TEST(Stm32f4Usart, BytesArrivingWithTheReceiverOffAreDroppedAndCounted) {
  Fixture f;
  f.wr(usart::BRR, 139);
  f.wr(usart::CR1, usart::CR1_UE);
  const uint8_t b = 'z';
  f.u.receive(&b, 1);
  f.at_ps(f.clock.now_ps() + kFramePs);
  EXPECT_FALSE(f.rd(usart::SR) & usart::RXNE);
  EXPECT_EQ(f.u.stats().rx_dropped, 1u);
}

TEST(Stm32f4Usart, InterruptLineFollowsFlagsAndEnables) {
  Fixture f;
  const int irq = usart_instance(2).irq;
  f.setup_115200();
  EXPECT_FALSE(f.nvic.irq_line(irq));
  f.wr(usart::CR1, usart::CR1_UE | usart::CR1_TE | usart::CR1_RE | usart::CR1_TXEIE);
  EXPECT_TRUE(f.nvic.irq_line(irq));  // TXE is set
  f.wr(usart::CR1, usart::CR1_UE | usart::CR1_TE | usart::CR1_RE | usart::CR1_RXNEIE);
  EXPECT_FALSE(f.nvic.irq_line(irq));
  const uint8_t b = 'q';
  f.u.receive(&b, 1);
  f.at_ps(f.clock.now_ps() + kFramePs);
  EXPECT_TRUE(f.nvic.irq_line(irq));
  EXPECT_TRUE(f.nvic.pending(exc::irq(irq)));
  f.rd(usart::DR);
  EXPECT_FALSE(f.nvic.irq_line(irq));
}

TEST(Stm32f4Usart, UnmodelledFeaturesAreRefused) {
  Fixture f;
  EXPECT_FALSE(f.u.write(usart::CR1, 4, usart::CR1_UE | (1u << 10), f.why));  // PCE
  EXPECT_NE(f.why.find("not modelled"), std::string::npos);
  EXPECT_FALSE(f.u.write(usart::CR3, 4, 1u << 7, f.why));  // DMAT
  EXPECT_FALSE(f.u.write(usart::CR2, 4, 1u << 14, f.why));  // LINEN
  EXPECT_FALSE(f.u.write(usart::DR, 4, 'a', f.why));  // UE = 0
  uint32_t v;
  EXPECT_FALSE(f.u.read(0x1C, 4, v, f.why));
}

TEST(Stm32f4Usart, AccessWithTheClockOffIsServedAsTheChipDoesWithANote) {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};
  Nvic nvic;
  Usart u{usart_instance(1), clock, rcc, nvic};
  std::string why;
  uint32_t v = 1;
  EXPECT_TRUE(u.read(usart::SR, 4, v, why));
  EXPECT_EQ(v, 0u);
  EXPECT_NE(why.find("clock enable off"), std::string::npos);
}

}  // namespace
