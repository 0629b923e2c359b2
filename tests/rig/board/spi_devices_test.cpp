// SPI1 with its GPIO chip select, and the nRF24L01 emulator behind it, on
// the whole emulated machine: a hand-assembled program frames each
// transaction with PE7 (CS low, bytes through SPI1_DR, CS high), as the
// port's SpiMasterPort does, drives CE on PE10 and reads IRQ on PE12; it
// checks every MISO byte itself (a wrong byte exits with status 1). The
// rig's side checks what the radio kept and sent, and that a word with no
// chip select low and one behind the declared but empty PE8 are noted.
#include "rig/board/spi_devices.hpp"

#include <gtest/gtest.h>

#include <string>

#include "emulators/nrf24l01/nrf24l01_emulator.hpp"
#include "thumb_program.hpp"

namespace {

using emulators::stm32f4::Machine;
using emulators::stm32f4::RunState;
using stm32f4_test::Program;

constexpr uint32_t kGpioE = 0x40021000u, kSpi1 = 0x40013000u;
constexpr int kModer = 0x00, kPupdr = 0x0C, kIdr = 0x10, kBsrr = 0x18;
constexpr int kSr = 0x08, kDr = 0x0C;

// r0 = GPIOE, r1 = SPI1, r6 = PE7 set, r7 = PE7 reset; r2-r5 scratch.
class RadioProgram {
 public:
  Program p;
  void cs_low() { p.str(7, 0, kBsrr); }
  void cs_high() { p.str(6, 0, kBsrr); }
  // One byte through SPI1_DR; expect >= 0: the MISO byte must be that.
  void exchange(int mosi, int expect) {
    const std::string wait = "w" + std::to_string(n_++);
    p.movs(2, mosi);
    p.str(2, 1, kDr);
    p.label(wait);
    p.ldr(2, 1, kSr);
    p.lsls(3, 2, 31);  // RXNE (bit 0) to bit 31: Z while it is clear
    p.beq(wait);
    p.ldr(2, 1, kDr);
    if (expect >= 0) {
      p.cmp(2, expect);
      fail_unless_eq();
    }
  }
  // The instruction before sets Z when the check holds.
  void fail_unless_eq() {
    const std::string ok = "ok" + std::to_string(n_++);
    p.beq(ok);
    p.movs(0, 0x18);  // SYS_EXIT, reason r1 (not ApplicationExit): status 1
    p.movs(1, 0);
    p.bkpt_semihost();
    p.label(ok);
  }
  void fail_unless_ne() {
    const std::string ok = "ok" + std::to_string(n_++);
    p.bne(ok);
    p.movs(0, 0x18);
    p.movs(1, 0);
    p.bkpt_semihost();
    p.label(ok);
  }
  void transaction(std::initializer_list<std::pair<int, int>> bytes) {
    cs_low();
    for (const auto& [mosi, expect] : bytes) exchange(mosi, expect);
    cs_high();
  }
  void pool_here() {
    const std::string past = "pool" + std::to_string(n_++);
    p.b(past);
    p.pool();
    p.label(past);
  }

 private:
  int n_ = 0;
};

constexpr int kStatus = 0x0E;  // reset STATUS: RX_P_NO empty, no flags

TEST(BoardSpiDevices, TheRadioAnswersThroughSpi1AndItsChipSelect) {
  RadioProgram r;
  Program& p = r.p;
  p.label("reset");
  p.ldr_const(2, 0x40023830u);  // RCC_AHB1ENR: GPIOE
  p.movs(3, 1 << 4);
  p.str(3, 2, 0);
  p.ldr_const(2, 0x40023844u);  // RCC_APB2ENR: SPI1
  p.ldr_const(3, 1u << 12);
  p.str(3, 2, 0);
  p.ldr_const(0, kGpioE);
  p.ldr_const(1, kSpi1);
  p.movs(6, 1 << 7);
  p.ldr_const(7, 1u << (7 + 16));
  p.ldr_const(2, (1u << 7) | (1u << 8));  // both chip selects high before they become outputs
  p.str(2, 0, kBsrr);
  p.ldr_const(2, (1u << 14) | (1u << 16) | (1u << 20));  // PE7, PE8, PE10 outputs
  p.str(2, 0, kModer);
  p.ldr_const(2, 1u << 24);  // PE12 pull-up (IRQ is open drain)
  p.str(2, 0, kPupdr);
  p.ldr_const(2, (1u << 2) | (1u << 6) | (1u << 8) | (1u << 9));  // MSTR SPE SSI SSM, SCK = PCLK2 / 2
  p.str(2, 1, 0);
  p.ldr_const(5, 32000);  // 2 instructions a turn at 16 MHz: 4 ms
  p.ldr_const(4, 1u << 12);
  r.pool_here();

  r.transaction({{0x03, kStatus}, {0xFF, 0x03}});      // R_REGISTER SETUP_AW: reset value
  r.transaction({{0x25, kStatus}, {76, -1}});          // W_REGISTER RF_CH = 76
  r.transaction({{0x05, kStatus}, {0xFF, 76}});        // read back
  r.transaction({{0x26, kStatus}, {0x07, -1}});        // RF_SETUP: 1 Mbps (the station's rate)
  r.transaction({{0x20, kStatus}, {0x0A, -1}});        // CONFIG: EN_CRC, PWR_UP (1.5 ms to standby)
  r.cs_low();                                          // W_TX_PAYLOAD, 32 bytes
  r.exchange(0xA0, kStatus);
  for (int i = 0; i < 32; ++i) r.exchange(i + 1, 0);
  r.cs_high();
  r.transaction({{0x17, kStatus}, {0xFF, 0x01}});      // FIFO_STATUS: TX not empty, RX empty
  p.ldr_const(2, 1u << 10);                            // CE high: the payload goes on air
  p.str(2, 0, kBsrr);
  r.pool_here();
  p.label("delay");
  p.subs(5, 1);
  p.bne("delay");
  p.ldr(2, 0, kIdr);                                   // IRQ low: TX_DS
  p.tst(2, 4);
  r.fail_unless_eq();
  r.transaction({{0xFF, kStatus | 0x20}});             // NOP: STATUS with TX_DS
  r.transaction({{0x27, kStatus | 0x20}, {0x20, -1}}); // clear TX_DS
  p.ldr(2, 0, kIdr);                                   // IRQ released: the pull-up
  p.tst(2, 4);
  r.fail_unless_ne();
  r.exchange(0x55, 0xFF);                              // no chip select low: all ones
  p.lsls(2, 7, 1);                                     // PE8 low: nothing modelled there
  p.str(2, 0, kBsrr);
  r.exchange(0x55, 0xFF);
  p.lsls(2, 6, 1);
  p.str(2, 0, kBsrr);
  p.exit_ok();
  p.pool();

  emulators::nrf24l01::Nrf24l01Emulator radio(7);
  const uint64_t origin_ps = 0;
  rig::board::SpiWiring wiring(origin_ps);
  Machine m;
  m.load(p.image());
  wiring.connect(m);
  wiring.attach_spi(1, {4, 7}, &radio, "nRF24L01");
  wiring.attach_spi(1, {4, 8}, nullptr, "no device");
  wiring.wire_output({4, 10}, &radio, emulators::nrf24l01::kPinCe);
  wiring.wire_input({4, 12}, &radio, emulators::nrf24l01::kPinIrq);
  ASSERT_EQ(m.run_until_us(20'000), RunState::exited) << m.error();
  std::string notes;
  for (const auto& n : wiring.notes()) notes += n.text + " x" + std::to_string(n.count) + "\n";
  EXPECT_EQ(m.exit_status(), 0) << "a MISO byte or the IRQ level was wrong; notes:\n" << notes;

  EXPECT_EQ(radio.register_value(emulators::nrf24l01::Reg::rf_ch), 76);
  ASSERT_EQ(radio.received().size(), 1u);
  const auto& got = radio.received()[0];
  ASSERT_EQ(got.payload.size(), 32u);
  for (size_t i = 0; i < 32; ++i) EXPECT_EQ(got.payload[i], i + 1) << i;
  // On air after Tpd2stby (1.5 ms from PWR_UP), 130 us of settling and the
  // packet's 329 bits at 1 Mbps.
  EXPECT_GE(got.received_us, 1500u + 130u + 329u);
  EXPECT_LT(got.received_us, 4000u);

  EXPECT_EQ(wiring.transactions(), 9u);
  EXPECT_EQ(wiring.words_served(), 2u * 7 + 33 + 1);
  ASSERT_EQ(wiring.notes().size(), 2u) << notes;
  EXPECT_EQ(wiring.notes()[0].text, "SPI1: a word clocked with no chip select low: MISO reads all ones");
  EXPECT_EQ(wiring.notes()[1].text,
            "SPI1: a word clocked with chip select PE8 (no device) low: no device is modelled behind it, MISO "
            "reads all ones");
  EXPECT_EQ(wiring.words_unserved(), 2u);
}

}  // namespace
