// The server answers tunnelled transactions with what the emulators say.
#include <gtest/gtest.h>

#include "test_targets.hpp"

namespace rig::sensor_bus {
namespace {

using namespace testing;
using protocols::BusReply;
using protocols::SensorBusId;
using protocols::SensorOp;

struct Rig {
  FrameQueue bus;
  SensorBusServer server{bus};
  RegisterTarget imu{0x68};
  ShiftTarget radio;
  Rig() {
    EXPECT_TRUE(server.i2c_bus(SensorBusId::i2c1).attach(imu));
    EXPECT_TRUE(server.attach_spi(SensorBusId::spi2, 0, radio));
    EXPECT_TRUE(server.attach_gpio(0, radio, 0));  // hal::Pin::radio_ce
    EXPECT_TRUE(server.attach_gpio(1, radio, 1));  // hal::Pin::radio_irq
  }
};

TEST(SensorBusServer, AnswersAnI2cReadWithTheTargetsRegisters) {
  Rig rig;
  const auto r = transact(rig.server, rig.bus, i2c_read(7, 0x68, 0x3B, 14), 1'234);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::ack);
  ASSERT_EQ(r->rx_len, 14);
  for (uint8_t i = 0; i < 14; ++i) EXPECT_EQ(r->rx[i], 0xA0 ^ (0x3B + i)) << "byte " << int(i);
  EXPECT_EQ(rig.imu.calls, 1);
  EXPECT_EQ(rig.imu.last_time_us, 1'234u) << "the emulator sees the request's bus time";
  ASSERT_EQ(rig.bus.frames.size(), protocols::sensor_frames_for(14));
  for (const FrameQueue::Timed& t : rig.bus.frames) {
    EXPECT_EQ(t.at_us, 1'234u);
    EXPECT_EQ(t.frame.id >> 8, 0x020107u) << "response kind, FC node, txn 7";
  }
}

TEST(SensorBusServer, AnI2cWriteChangesTheTargetsRegisters) {
  Rig rig;
  protocols::SensorRequest q = i2c_read(1, 0x68, 0x6B, 0);
  q.tx_len = 2;
  q.tx[1] = 0x01;
  const auto r = transact(rig.server, rig.bus, q, 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::ack);
  EXPECT_EQ(r->rx_len, 0);
  EXPECT_EQ(rig.imu.regs[0x6B], 0x01);
}

TEST(SensorBusServer, NacksAnAbsentAddress) {
  Rig rig;
  const auto r = transact(rig.server, rig.bus, i2c_read(2, 0x42, 0x00, 4), 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::nack_address);
  EXPECT_EQ(r->rx_len, 0);
  EXPECT_EQ(rig.imu.calls, 0);
  EXPECT_EQ(rig.server.stats().replies_nack_address, 1u);
}

TEST(SensorBusServer, NacksAnI2cTransferOnAnotherBus) {
  Rig rig;
  protocols::SensorRequest q = i2c_read(3, 0x68, 0x75, 1);
  q.bus = SensorBusId::i2c2;
  const auto r = transact(rig.server, rig.bus, q, 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::nack_address);
}

TEST(SensorBusServer, CarriesAThirtyThreeByteSpiWriteBothWays) {
  Rig rig;
  protocols::SensorRequest q;
  q.node = protocols::sensor_node::flight_controller;
  q.txn = 200;
  q.op = SensorOp::spi_transfer;
  q.bus = SensorBusId::spi2;
  q.address = 0;
  q.tx_len = q.rx_len = 33;
  q.tx[0] = 0xA0;  // nRF24L01 W_TX_PAYLOAD
  for (uint8_t i = 1; i < 33; ++i) q.tx[i] = static_cast<uint8_t>(i * 7);
  const auto r = transact(rig.server, rig.bus, q, 50);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::ack);
  ASSERT_EQ(r->rx_len, 33);
  ASSERT_EQ(rig.radio.received.size(), 33u);
  EXPECT_EQ(rig.radio.calls, 1) << "one chip-select cycle";
  for (uint8_t i = 0; i < 33; ++i) {
    EXPECT_EQ(rig.radio.received[i], q.tx[i]);
    EXPECT_EQ(r->rx[i], i == 0 ? 0x0E : q.tx[i - 1]) << "full duplex, byte " << int(i);
  }
  EXPECT_EQ(rig.bus.frames.size(), 5u) << "3 + 4 x 8 >= 33 bytes";
}

TEST(SensorBusServer, AnEmptyChipSelectIsANack) {
  Rig rig;
  protocols::SensorRequest q;
  q.op = SensorOp::spi_transfer;
  q.bus = SensorBusId::spi2;
  q.address = 3;
  q.tx_len = q.rx_len = 2;
  const auto r = transact(rig.server, rig.bus, q, 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::nack_address);
}

TEST(SensorBusServer, RoutesGpioWritesAndReadsToTheDevicesPins) {
  Rig rig;
  protocols::SensorRequest w;
  w.op = SensorOp::gpio_write;
  w.bus = SensorBusId::gpio;
  w.address = 0;
  w.tx_len = 1;
  w.tx[0] = 1;
  ASSERT_TRUE(transact(rig.server, rig.bus, w, 0));
  EXPECT_TRUE(rig.radio.ce);

  protocols::SensorRequest rd;
  rd.txn = 1;
  rd.op = SensorOp::gpio_read;
  rd.bus = SensorBusId::gpio;
  rd.address = 1;
  rd.rx_len = 1;
  rig.radio.irq = true;
  auto r = transact(rig.server, rig.bus, rd, 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rx[0], 1);
  rig.radio.irq = false;
  rd.txn = 2;
  r = transact(rig.server, rig.bus, rd, 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rx[0], 0);

  rd.txn = 3;
  rd.address = 2;  // hal::Pin::led_status: nothing routed
  r = transact(rig.server, rig.bus, rd, 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::nack_address);
}

TEST(SensorBusServer, ServesTwoNodesWhoseFramesInterleave) {
  Rig rig;
  protocols::SensorRequest fc = i2c_read(9, 0x68, 0x10, 0);
  fc.tx_len = 20;
  for (uint8_t i = 1; i < 20; ++i) fc.tx[i] = i;
  protocols::SensorRequest det = i2c_read(9, 0x68, 0x80, 6);
  det.node = protocols::sensor_node::detector;
  protocols::CanFrame a[protocols::kSensorMaxFrames], b[protocols::kSensorMaxFrames];
  const size_t na = protocols::encode_sensor_request(fc, a, protocols::kSensorMaxFrames);
  const size_t nb = protocols::encode_sensor_request(det, b, protocols::kSensorMaxFrames);
  ASSERT_EQ(na, 4u);
  ASSERT_EQ(nb, 1u);
  rig.server.receive(a[0], 10);
  rig.server.receive(a[1], 10);
  rig.server.receive(b[0], 11);  // the detector's read lands in the middle
  rig.server.receive(a[2], 12);
  rig.server.receive(a[3], 12);
  protocols::SensorResponseAssembler fc_node(fc.node), det_node(det.node);
  fc_node.expect(fc);
  det_node.expect(det);
  bool fc_done = false, det_done = false;
  for (const FrameQueue::Timed& t : rig.bus.frames) {
    if (t.frame.id >> 16 == 0x0201) fc_done |= fc_node.push(t.frame);
    if (t.frame.id >> 16 == 0x0202) det_done |= det_node.push(t.frame);
  }
  ASSERT_TRUE(fc_done);
  ASSERT_TRUE(det_done);
  EXPECT_EQ(det_node.response().rx[0], 0xA0 ^ 0x80);
  EXPECT_EQ(rig.imu.regs[0x10], 1) << "the FC's 19-byte write landed";
  EXPECT_EQ(rig.imu.regs[0x10 + 18], 19);
  EXPECT_EQ(rig.server.stats().requests, 2u);
}

}  // namespace
}  // namespace rig::sensor_bus
