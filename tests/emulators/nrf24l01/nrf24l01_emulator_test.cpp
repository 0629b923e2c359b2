#include "emulators/nrf24l01/nrf24l01_emulator.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using emulators::nrf24l01::Nrf24l01Emulator;

uint8_t xfer(Nrf24l01Emulator& e, uint64_t t, std::vector<uint8_t> tx, std::vector<uint8_t>* rx_out = nullptr) {
  std::vector<uint8_t> rx(tx.size());
  e.transfer(t, tx.data(), rx.data(), tx.size());
  if (rx_out) *rx_out = rx;
  return rx[0];  // STATUS
}

// Power up as PTX with auto-ack, ready to send (the bare register sequence).
void bring_up(Nrf24l01Emulator& e, uint8_t retries = 0x13) {
  xfer(e, 0, {0x20 | 0x00, 0x0E});  // CONFIG: EN_CRC, CRCO, PWR_UP
  xfer(e, 0, {0x20 | 0x04, retries});
  xfer(e, 0, {0x20 | 0x05, 76});
  xfer(e, 0, {0x20 | 0x06, 0x07});
  e.set_input_pin(emulators::nrf24l01::kPinCe, true, 2000);
}

TEST(Nrf24l01Emulator, StatusComesFirstWithResetValues) {
  Nrf24l01Emulator e(1);
  std::vector<uint8_t> rx;
  EXPECT_EQ(xfer(e, 0, {0x00 | 0x07, 0xFF}, &rx), 0x0E);
  EXPECT_EQ(xfer(e, 0, {0x00 | 0x05, 0xFF}, &rx), 0x0E);
  EXPECT_EQ(rx[1], 0x02);  // RF_CH reset value
  xfer(e, 0, {0x00 | 0x10, 0, 0, 0, 0, 0}, &rx);
  for (int i = 1; i <= 5; ++i) EXPECT_EQ(rx[i], 0xE7);
}

TEST(Nrf24l01Emulator, PayloadGoesOutAfterSettlingAndAirTime) {
  Nrf24l01Emulator e(1);
  bring_up(e);
  std::vector<uint8_t> payload(33, 0x5A);
  payload[0] = 0xA0;
  xfer(e, 10000, payload);
  e.advance_to(20000);
  ASSERT_EQ(e.received().size(), 1u);
  EXPECT_EQ(e.received()[0].received_us, 10000u + 130u + (8u * (1 + 5 + 32 + 2) + 9u));
  EXPECT_EQ(xfer(e, 20000, {0xFF}) & 0x20, 0x20);  // TX_DS
  EXPECT_FALSE(e.output_pin(emulators::nrf24l01::kPinIrq));  // IRQ low
  xfer(e, 20000, {0x20 | 0x07, 0x20});  // clear TX_DS
  EXPECT_TRUE(e.output_pin(emulators::nrf24l01::kPinIrq));
}

TEST(Nrf24l01Emulator, NoStationMeansRetriesThenMaxRtAndThePayloadStays) {
  Nrf24l01Emulator e(1);
  auto st = e.station();
  st.channel = 10;  // listening elsewhere
  e.set_station(0, st);
  bring_up(e, 0x25);  // ARD 750 us, ARC 5
  xfer(e, 10000, {0xA0, 1, 2, 3});
  e.advance_to(30000);
  EXPECT_EQ(e.attempts(), 6u);  // first try + 5 retries
  EXPECT_EQ(xfer(e, 30000, {0xFF}) & 0x10, 0x10);  // MAX_RT
  std::vector<uint8_t> rx;
  xfer(e, 30000, {0x17, 0}, &rx);
  EXPECT_EQ(rx[1] & 0x10, 0);  // TX FIFO not empty
  xfer(e, 30000, {0x08, 0}, &rx);
  EXPECT_EQ(rx[1] >> 4, 1);    // PLOS_CNT
  EXPECT_TRUE(e.received().empty());
}

TEST(Nrf24l01Emulator, WithoutRxAddrP0EqualToTxAddrTheAckIsNeverHeard) {
  Nrf24l01Emulator e(1);
  bring_up(e);
  xfer(e, 0, {0x20 | 0x0A, 1, 2, 3, 4, 5});  // RX_ADDR_P0 differs from TX_ADDR
  xfer(e, 10000, {0xA0, 9});
  e.advance_to(30000);
  EXPECT_EQ(e.received().size(), 1u);               // the station got it once (duplicates dropped)
  EXPECT_EQ(xfer(e, 30000, {0xFF}) & 0x10, 0x10);  // but the radio saw no ACK
}

TEST(Nrf24l01Emulator, SameSeedSameLosses) {
  auto run = [](uint64_t seed) {
    Nrf24l01Emulator e(seed);
    auto st = e.station();
    st.loss_probability = 0.5;
    e.set_station(0, st);
    bring_up(e, 0x00);  // no retries
    std::vector<uint64_t> times;
    for (int i = 0; i < 40; ++i) {
      const uint64_t t = 10000u + 5000u * i;
      xfer(e, t, {0xFF});
      xfer(e, t, {0x20 | 0x07, 0x70});
      xfer(e, t, {0xE1});
      xfer(e, t, {0xA0, static_cast<uint8_t>(i)});
    }
    e.advance_to(400000);
    for (const auto& p : e.received()) times.push_back(p.received_us);
    return times;
  };
  const auto a = run(8);
  EXPECT_EQ(a, run(8));
  EXPECT_GT(a.size(), 8u);
  EXPECT_LT(a.size(), 32u);
}

}  // namespace

// The air path sees each attempt with its air-time span and payload; an
// attempt it spoils is neither received nor acknowledged, so the radio
// retries, and one it carries again is delivered once.
TEST(Nrf24l01Emulator, AirPathSpoilsAttemptsAndTheRadioRetries) {
  struct SpoilFirst final : emulators::nrf24l01::AirPath {
    int calls = 0;
    std::vector<std::pair<uint64_t, uint64_t>> spans;
    bool carries(uint64_t start_us, uint64_t end_us, const std::vector<uint8_t>& payload) override {
      spans.emplace_back(start_us, end_us);
      EXPECT_EQ(payload, (std::vector<uint8_t>{7, 8}));
      return ++calls > 2;  // the first two attempts are spoilt
    }
  } air;
  Nrf24l01Emulator e(1);
  e.set_air_path(&air);
  bring_up(e, 0x05);  // ARD 250 us, ARC 5
  xfer(e, 10000, {0xA0, 7, 8});
  e.advance_to(30000);
  EXPECT_EQ(air.calls, 3);
  EXPECT_EQ(e.attempts(), 3u);
  ASSERT_EQ(e.received().size(), 1u);
  const uint64_t air_us = 8u * (1 + 5 + 2 + 2) + 9u;
  EXPECT_EQ(air.spans[0].first, 10000u + 130u);
  EXPECT_EQ(air.spans[0].second, 10000u + 130u + air_us);
  EXPECT_EQ(e.received()[0].received_us, air.spans[2].second);
  EXPECT_EQ(xfer(e, 30000, {0xFF}) & 0x30, 0x20);  // TX_DS, no MAX_RT
  std::vector<uint8_t> rx;
  xfer(e, 30000, {0x08, 0}, &rx);
  EXPECT_EQ(rx[1] & 0x0F, 2);  // ARC_CNT: two retries
}

namespace {

// The byte-level face (chip select, bytes, chip select) as an MCU's SPI
// master and GPIO chip select drive it.
std::vector<uint8_t> stream(Nrf24l01Emulator& e, uint64_t cs_low_us, std::vector<uint8_t> tx, uint64_t byte_us,
                            uint64_t cs_high_us) {
  std::vector<uint8_t> rx;
  e.select(cs_low_us);
  for (size_t i = 0; i < tx.size(); ++i) rx.push_back(e.exchange(tx[i], cs_low_us + (i + 1) * byte_us));
  e.deselect(cs_high_us);
  return rx;
}

TEST(Nrf24l01EmulatorStream, RegistersReadAndWrittenByteByByte) {
  Nrf24l01Emulator e(1);
  EXPECT_EQ(stream(e, 0, {0x03, 0xFF}, 2, 10), (std::vector<uint8_t>{0x0E, 0x03}));  // SETUP_AW reset value
  EXPECT_EQ(stream(e, 20, {0x30, 1, 2, 3, 4, 5}, 2, 40), (std::vector<uint8_t>{0x0E, 0, 0, 0, 0, 0}));  // TX_ADDR
  EXPECT_EQ(e.tx_address(), (std::array<uint8_t, 5>{1, 2, 3, 4, 5}));
  EXPECT_EQ(stream(e, 50, {0x10, 0, 0, 0, 0, 0, 0}, 2, 70), (std::vector<uint8_t>{0x0E, 1, 2, 3, 4, 5, 0}));
  // A write takes effect at the rising edge, not before.
  e.select(100);
  e.exchange(0x25, 102);
  e.exchange(40, 104);
  EXPECT_EQ(e.register_value(emulators::nrf24l01::Reg::rf_ch), 0x02);
  e.deselect(106);
  EXPECT_EQ(e.register_value(emulators::nrf24l01::Reg::rf_ch), 40);
  // MISO with the chip select high: nobody drives it.
  EXPECT_EQ(e.exchange(0xFF, 110), 0xFF);
}

TEST(Nrf24l01EmulatorStream, StatusIsLatchedAtTheFallingEdgeAndThePayloadQueuedAtTheRisingEdge) {
  Nrf24l01Emulator e(1);
  bring_up(e);
  std::vector<uint8_t> payload(33, 0x5A);
  payload[0] = 0xA0;
  stream(e, 10000, payload, 2, 10070);
  ASSERT_TRUE(e.received().empty());
  const uint64_t on_air_us = 10070u + 130u + (8u * (1 + 5 + 32 + 2) + 9u);
  e.advance_to(on_air_us);
  ASSERT_EQ(e.received().size(), 1u);
  EXPECT_EQ(e.received()[0].received_us, on_air_us);  // from the rising edge, as W_TX_PAYLOAD completes there
  // Selected before TX_DS rose: the STATUS byte is the one latched at the
  // falling edge; a STATUS read's data byte, taken after the command byte,
  // already shows it.
  Nrf24l01Emulator f(1);
  bring_up(f);
  stream(f, 10000, payload, 2, 10070);
  const auto rx = stream(f, on_air_us - 1, {0x07, 0xFF}, 2, on_air_us + 3);
  EXPECT_EQ(rx[0], 0x0E);
  EXPECT_EQ(rx[1], 0x2E);
}

TEST(Nrf24l01EmulatorStream, TransferEqualsTheStreamAtOneTime) {
  Nrf24l01Emulator a(3), b(3);
  bring_up(a);
  bring_up(b);
  const std::vector<std::vector<uint8_t>> commands = {
      {0x07, 0}, {0xA0, 1, 2, 3, 4}, {0x17, 0}, {0xFF}, {0x10, 0, 0, 0, 0, 0}, {0xE1}, {0x27, 0x70}, {0x08, 0}};
  uint64_t t = 5000;
  for (const auto& c : commands) {
    std::vector<uint8_t> rx;
    xfer(a, t, c, &rx);
    EXPECT_EQ(stream(b, t, c, 0, t), rx);
    t += 700;
  }
  EXPECT_EQ(a.attempts(), b.attempts());
  EXPECT_EQ(a.received().size(), b.received().size());
}

}  // namespace
