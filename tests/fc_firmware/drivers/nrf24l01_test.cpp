// nRF24L01 driver against its emulator and the ground-station sink.
#include "fc/drivers/nrf24l01.hpp"

#include <gtest/gtest.h>

#include "emulators/nrf24l01/nrf24l01_emulator.hpp"
#include "test_support/spi_over_target.hpp"

namespace {

using emulators::nrf24l01::Nrf24l01Emulator;
using fc::drivers::DeviceState;
using fc::drivers::Nrf24l01;

struct Rig {
  test_support::SimClock clock;
  Nrf24l01Emulator radio{11};
  test_support::SpiOverTargets spi{clock};
  test_support::WiredGpio gpio{clock};
  Nrf24l01 driver{spi, 0, gpio, hal::Pin::radio_ce};
  Rig() {
    spi.attach(0, radio);
    gpio.wire_output(hal::Pin::radio_ce, radio, emulators::nrf24l01::kPinCe);
    gpio.wire_input(hal::Pin::radio_irq, radio, emulators::nrf24l01::kPinIrq);
  }
  bool send_after_ms(int ms, uint8_t tag) {
    clock.advance_us(1000u * ms);
    uint8_t payload[10];
    for (uint8_t i = 0; i < 10; ++i) payload[i] = static_cast<uint8_t>(tag + i);
    return driver.send(payload, sizeof payload);
  }
};

TEST(Nrf24l01Driver, ConfiguresAsPtxAndPowersUp) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  using emulators::nrf24l01::Reg;
  EXPECT_EQ(rig.radio.register_value(Reg::config), 0x4E);  // EN_CRC, CRCO, PWR_UP, MASK_RX_DR, PTX
  EXPECT_EQ(rig.radio.register_value(Reg::rf_ch), 76);
  EXPECT_EQ(rig.radio.register_value(Reg::rf_setup), 0x07);
  EXPECT_EQ(rig.radio.register_value(Reg::setup_retr), 0x13);
  EXPECT_EQ(rig.radio.register_value(Reg::en_aa), 0x01);
  EXPECT_GE(rig.clock.now_us(), 101500u);  // power-on reset + Tpd2stby, from the clock
}

TEST(Nrf24l01Driver, PayloadsReachTheGroundStationWithTimestamps) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  for (uint8_t k = 0; k < 5; ++k) ASSERT_TRUE(rig.send_after_ms(50, static_cast<uint8_t>(10 * k)));
  rig.clock.advance_us(50000);
  rig.radio.advance_to(rig.clock.now_us());
  const auto& got = rig.radio.received();
  ASSERT_EQ(got.size(), 5u);
  for (size_t k = 0; k < got.size(); ++k) {
    ASSERT_EQ(got[k].payload.size(), 32u);  // static payload width
    EXPECT_EQ(got[k].payload[0], 10 * k);
    EXPECT_EQ(got[k].payload[9], 10 * k + 9);
    EXPECT_EQ(got[k].payload[10], 0);  // padding
    // on air 130 us settle + (1+5+32+2)*8+9 bits at 1 Mbps after the write
    const uint64_t written_us = 101500u + 50000u * (k + 1);
    EXPECT_GE(got[k].received_us, written_us + 130 + 329);
    EXPECT_LE(got[k].received_us, written_us + 1000);
  }
  EXPECT_TRUE(rig.send_after_ms(50, 0));
  EXPECT_EQ(rig.driver.stats().delivered, 5u);  // TX_DS seen for each
  EXPECT_EQ(rig.driver.stats().lost, 0u);
}

TEST(Nrf24l01Driver, OutOfRangeCountsLostAndKeepsGoing) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  auto station = rig.radio.station();
  station.in_range = false;
  rig.radio.set_station(rig.clock.now_us(), station);
  for (int k = 0; k < 6; ++k) EXPECT_TRUE(rig.send_after_ms(50, 1));
  EXPECT_EQ(rig.driver.stats().lost, 5u);  // MAX_RT of each earlier one, flushed
  EXPECT_TRUE(rig.radio.received().empty());
  rig.clock.advance_us(10000);  // the last one's retries run out while still out of range
  station.in_range = true;
  rig.radio.set_station(rig.clock.now_us(), station);
  EXPECT_TRUE(rig.send_after_ms(50, 2));
  rig.clock.advance_us(5000);
  rig.radio.advance_to(rig.clock.now_us());
  ASSERT_EQ(rig.radio.received().size(), 1u);
  EXPECT_EQ(rig.radio.received()[0].payload[0], 2);
  EXPECT_EQ(rig.driver.health().state, DeviceState::ok);
}

TEST(Nrf24l01Driver, DisconnectedOrDeadChipIsAbsent) {
  Rig a;
  a.radio.faults().disconnected = true;
  EXPECT_EQ(a.driver.init(a.clock), DeviceState::absent);
  Rig b;
  b.radio.faults().dead_chip = true;
  EXPECT_EQ(b.driver.init(b.clock), DeviceState::absent);
}

TEST(Nrf24l01Driver, TransmitterThatNeverFinishesIsStuck) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  rig.radio.faults().stuck = true;
  int accepted = 0;
  for (int k = 0; k < 3 + Nrf24l01::kStuckSends; ++k) accepted += rig.send_after_ms(50, 1) ? 1 : 0;
  EXPECT_EQ(accepted, 3);  // the FIFO's depth
  EXPECT_EQ(rig.driver.health().state, DeviceState::lost);
  EXPECT_EQ(rig.driver.health().stuck_events, 1u);
}

TEST(Nrf24l01Driver, IrqPinFollowsUnmaskedFlags) {
  Rig rig;
  ASSERT_EQ(rig.driver.init(rig.clock), DeviceState::ok);
  EXPECT_TRUE(rig.gpio.read(hal::Pin::radio_irq));  // idle high
  ASSERT_TRUE(rig.send_after_ms(1, 0));
  rig.clock.advance_us(2000);
  rig.radio.advance_to(rig.clock.now_us());
  EXPECT_FALSE(rig.gpio.read(hal::Pin::radio_irq));  // TX_DS pulls it low
  ASSERT_TRUE(rig.send_after_ms(1, 0));               // send() clears the flag first
  EXPECT_EQ(rig.driver.stats().delivered, 1u);
}

}  // namespace
