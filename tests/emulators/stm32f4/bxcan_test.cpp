// bxCAN1 against RM0090 32: the INAK/SLAK handshake, mailbox transmission
// at the BTR bit rate, ACK errors without a node, loopback into FIFO 0
// through the filters (mask and list, FMI numbering), FIFO overrun, the
// interrupt lines.
#include "emulators/stm32f4/bxcan.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace emulators::stm32f4;
using namespace emulators::stm32f4::bxcan;

struct Fixture {
  SimClock clock{16'000'000};
  Rcc rcc{8'000'000};  // PCLK1 16 MHz
  Nvic nvic;
  BxCan can{clock, rcc, nvic};
  std::vector<std::pair<CanWireFrame, uint64_t>> sent;
  std::string why;
  Fixture() { EXPECT_TRUE(rcc.write(rcc::APB1ENR, 4, 1u << 25, why)) << why; }
  uint32_t rd(uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(can.read(off, 4, v, why)) << why;
    return v;
  }
  void wr(uint32_t off, uint32_t v) { EXPECT_TRUE(can.write(off, 4, v, why)) << why; }
  void run_to(uint64_t ps) {
    clock.advance_to_cycle(clock.cycle_at_or_after(ps));
    can.advance();
  }
  void run_events() {
    for (int i = 0; i < 20 && can.next_event_ps() != kNever; ++i) run_to(can.next_event_ps());
  }
  // 500 kbit/s: BRP 1 (2 x 62.5 ns = 125 ns tq), 1 + 13 + 2 = 16 tq per bit.
  void init(uint32_t btr_extra = 0) {
    wr(MCR, INRQ);
    ASSERT_TRUE(rd(MSR) & INAK);
    wr(BTR, 1u | (12u << 16) | (1u << 20) | btr_extra);
    wr(FMR, rd(FMR) | 1u);
    wr(FS1R, 1u);     // bank 0: 32-bit
    wr(FM1R, 0);      // mask mode
    wr(BANK0, 0);
    wr(BANK0 + 4, 0); // mask 0: accept all
    wr(FA1R, 1u);
    wr(FMR, rd(FMR) & ~1u);
    wr(MCR, 0);
  }
  void send(uint32_t id, uint8_t dlc, int box = 0) {
    const uint32_t base = TX0 + 0x10u * static_cast<uint32_t>(box);
    wr(base + 4, dlc);
    wr(base + 8, 0x44332211u);
    wr(base + 12, 0x88776655u);
    wr(base, (id << 21) | TXRQ);
  }
};

constexpr uint64_t kBitPs = 2'000'000;  // 2 us at 500 kbit/s

TEST(Stm32f4BxCan, StartsAsleepAndLeavesInitialisationAfterElevenBits) {
  Fixture f;
  EXPECT_EQ(f.rd(MSR) & (INAK | SLAK), SLAK);
  f.wr(MCR, INRQ);
  EXPECT_EQ(f.rd(MSR) & (INAK | SLAK), INAK);
  f.wr(BTR, 1u | (12u << 16) | (1u << 20));
  EXPECT_EQ(f.can.bit_ps(), kBitPs);
  const uint64_t t0 = f.clock.now_ps();
  f.wr(MCR, 0);
  EXPECT_TRUE(f.rd(MSR) & INAK);
  f.run_to(t0 + 11 * kBitPs);
  EXPECT_FALSE(f.rd(MSR) & INAK);
  EXPECT_FALSE(f.can.write(BTR, 4, 0, f.why));  // BTR only in initialisation
}

TEST(Stm32f4BxCan, AnAcknowledgedFrameCompletesItsMailbox) {
  Fixture f;
  f.can.connect([&](const CanWireFrame& fr, uint64_t t) {
    f.sent.push_back({fr, t});
    return true;
  });
  f.init();
  f.run_events();
  const uint64_t t0 = f.clock.now_ps();
  f.send(0x123, 8);
  EXPECT_FALSE(f.rd(TSR) & (1u << 26));  // TME0 clear while pending
  f.run_events();
  ASSERT_EQ(f.sent.size(), 1u);
  EXPECT_EQ(f.sent[0].first.id, 0x123u);
  EXPECT_EQ(f.sent[0].first.dlc, 8);
  EXPECT_EQ(f.sent[0].first.data[0], 0x11);
  EXPECT_EQ(f.sent[0].first.data[7], 0x88);
  EXPECT_EQ(f.sent[0].second, t0 + (47 + 64) * kBitPs);
  const uint32_t tsr = f.rd(TSR);
  EXPECT_TRUE(tsr & (1u << 26));  // TME0
  EXPECT_EQ(tsr & 3u, 3u);        // RQCP0, TXOK0
  f.wr(TSR, 1u);
  EXPECT_EQ(f.rd(TSR) & 3u, 0u);
}

TEST(Stm32f4BxCan, WithoutANodeTheFrameGetsAckErrorsAndRetries) {
  Fixture f;
  f.init();
  f.wr(IER, 1u << 15);  // ERRIE
  f.run_events();
  f.send(0x10, 0);
  f.run_to(f.can.next_event_ps());
  EXPECT_EQ((f.rd(ESR) >> 4) & 7u, 3u);  // LEC: acknowledgment error
  EXPECT_TRUE(f.rd(MSR) & ERRI);
  EXPECT_TRUE(f.nvic.irq_line(kIrqSce));
  EXPECT_FALSE(f.rd(TSR) & (1u << 26));  // still pending: retransmitted
  EXPECT_NE(f.can.next_event_ps(), kNever);
  for (int i = 0; i < 20; ++i) f.run_to(f.can.next_event_ps());
  EXPECT_EQ((f.rd(ESR) >> 16) & 0xFFu, 128u);  // TEC stops at error passive
  EXPECT_TRUE(f.rd(ESR) & 2u);                // EPVF
}

TEST(Stm32f4BxCan, NartGivesUpAfterOneAttempt) {
  Fixture f;
  f.init();
  f.wr(MCR, NART);
  f.run_events();
  f.send(0x10, 0);
  f.run_events();
  const uint32_t tsr = f.rd(TSR);
  EXPECT_TRUE(tsr & (1u << 26));
  EXPECT_EQ(tsr & 0xFu, 1u | 8u);  // RQCP0, TERR0
}

TEST(Stm32f4BxCan, LoopbackReceivesThroughTheFilterIntoFifo0) {
  Fixture f;
  f.init(LBKM);
  f.wr(IER, 1u << 1);  // FMPIE0
  f.run_events();
  f.send(0x2AB, 2);
  f.run_events();
  EXPECT_EQ(f.rd(RF0R) & 3u, 1u);
  EXPECT_TRUE(f.nvic.irq_line(kIrqRx0));
  EXPECT_EQ(f.rd(RX0) >> 21, 0x2ABu);
  EXPECT_EQ(f.rd(RX0 + 4) & 0xFu, 2u);
  EXPECT_EQ(f.rd(RX0 + 8), 0x44332211u);
  f.wr(RF0R, 1u << 5);  // RFOM0
  EXPECT_EQ(f.rd(RF0R) & 3u, 0u);
  EXPECT_FALSE(f.nvic.irq_line(kIrqRx0));
}

TEST(Stm32f4BxCan, ListFiltersAndFmiNumbering) {
  Fixture f;
  f.wr(MCR, INRQ);
  f.wr(BTR, 1u | (12u << 16) | (1u << 20));
  f.wr(FMR, f.rd(FMR) | 1u);
  // Bank 0: 16-bit list (filters 0-3, FIFO 0); bank 1: 32-bit list (filters 4-5, FIFO 0).
  f.wr(FS1R, 1u << 1);
  f.wr(FM1R, 3u);
  f.wr(BANK0, (0x100u << 5) | ((0x101u << 5) << 16));
  f.wr(BANK0 + 4, (0x102u << 5) | ((0x103u << 5) << 16));
  f.wr(BANK0 + 8, 0x200u << 21);
  f.wr(BANK0 + 12, 0x201u << 21);
  f.wr(FA1R, 3u);
  f.wr(FMR, f.rd(FMR) & ~1u);
  f.wr(MCR, 0);
  f.run_events();
  auto fmi_of = [&](uint32_t id) -> int {
    CanWireFrame fr;
    fr.id = id;
    f.can.receive(fr);
    f.run_events();
    if ((f.rd(RF0R) & 3u) == 0) return -1;
    const int fmi = static_cast<int>((f.rd(RX0 + 4) >> 8) & 0xFFu);
    f.wr(RF0R, 1u << 5);
    return fmi;
  };
  EXPECT_EQ(fmi_of(0x100), 0);
  EXPECT_EQ(fmi_of(0x103), 3);
  EXPECT_EQ(fmi_of(0x201), 5);
  EXPECT_EQ(fmi_of(0x300), -1);  // no filter: dropped
}

TEST(Stm32f4BxCan, AFullFifoOverrunsTheLockedOrTheNewestFrame) {
  Fixture f;
  f.init();
  f.wr(MCR, RFLM);
  f.run_events();
  for (uint32_t id : {1u, 2u, 3u, 4u}) {
    CanWireFrame fr;
    fr.id = id;
    f.can.receive(fr);
  }
  f.run_events();
  const uint32_t rf0r = f.rd(RF0R);
  EXPECT_EQ(rf0r & 3u, 3u);
  EXPECT_TRUE(rf0r & (1u << 3));  // FULL
  EXPECT_TRUE(rf0r & (1u << 4));  // FOVR
  EXPECT_EQ(f.rd(RX0) >> 21, 1u);
}

TEST(Stm32f4BxCan, UnmodelledFeaturesAreRefused) {
  Fixture f;
  EXPECT_FALSE(f.can.write(MCR, 4, 1u << 7, f.why));   // TTCM
  EXPECT_FALSE(f.can.write(TSR, 4, 1u << 7, f.why));   // ABRQ0
  EXPECT_TRUE(f.can.write(FMR, 4, 0x2A1C0E00u, f.why)) << f.why;  // leave FINIT
  EXPECT_FALSE(f.can.write(FM1R, 4, 1u, f.why));  // filter configuration outside FINIT
  EXPECT_FALSE(f.can.write(FMR, 4, 0x2A1C1C00u, f.why));  // CAN2SB
}

}  // namespace

namespace {

// The far side's timing (rig/board BxCanFarSide): an answer given in the
// connect callback follows the frame it answers at that frame's end, even
// when the core's clock has run past it; receive_at holds a frame back to
// its time, and the model names that time as its next event.
TEST(Stm32f4BxCan, AnswersFollowTheirFrameAndHeldFramesWaitForTheirTime) {
  Fixture f;
  std::vector<uint64_t> answered_at;
  f.can.connect([&](const CanWireFrame& fr, uint64_t t) {
    f.sent.push_back({fr, t});
    CanWireFrame answer;
    answer.id = fr.id + 1;
    answer.dlc = 0;
    f.can.receive_at(answer, t);       // at once
    answer.id = fr.id + 2;
    f.can.receive_at(answer, t + 1'000'000'000);  // 1 ms later
    return true;
  });
  f.init();
  f.run_events();
  const uint64_t t0 = f.clock.now_ps();
  f.send(0x100, 0);
  const uint64_t end = t0 + 47 * kBitPs;
  f.run_to(end + 10 * kBitPs);  // the core runs past the frame's end before the model advances
  ASSERT_EQ(f.sent.size(), 1u);
  EXPECT_EQ(f.sent[0].second, end);
  // The first answer started at `end`, so it is complete 47 bits later.
  f.run_to(end + 47 * kBitPs);
  EXPECT_EQ(f.rd(RF0R) & 3u, 1u);
  EXPECT_EQ((f.rd(RX0) >> 21) & 0x7FFu, 0x101u);
  f.wr(RF0R, 1u << 5);
  // The held one: the next event is its time, it completes 47 bits after.
  EXPECT_EQ(f.can.next_event_ps(), end + 1'000'000'000);
  f.run_to(end + 1'000'000'000 + 47 * kBitPs - kBitPs);
  EXPECT_EQ(f.rd(RF0R) & 3u, 0u);  // on the wire since its time, not before
  EXPECT_EQ(f.can.next_event_ps(), end + 1'000'000'000 + 47 * kBitPs);
  f.run_to(end + 1'000'000'000 + 47 * kBitPs);
  EXPECT_EQ(f.rd(RF0R) & 3u, 1u);
  EXPECT_EQ((f.rd(RX0) >> 21) & 0x7FFu, 0x102u);
}

}  // namespace
