// The fault knobs: NACK a device, make it stuck or silent, delay responses.
#include <gtest/gtest.h>

#include "test_targets.hpp"

namespace rig::sensor_bus {
namespace {

using namespace testing;
using protocols::BusReply;
using protocols::SensorBusId;

struct Rig {
  FrameQueue bus;
  SensorBusServer server{bus};
  RegisterTarget imu{0x68};
  RegisterTarget flow{0x42};
  Rig() {
    EXPECT_TRUE(server.i2c_bus(SensorBusId::i2c1).attach(imu));
    EXPECT_TRUE(server.i2c_bus(SensorBusId::i2c1).attach(flow));
  }
};

TEST(DeviceFaults, ANackedDeviceIsNotCalledAndItsNeighbourStillAnswers) {
  Rig rig;
  DeviceFault nack;
  nack.nack_address = true;
  rig.server.set_fault({SensorBusId::i2c1, 0x68}, nack);
  auto r = transact(rig.server, rig.bus, i2c_read(1, 0x68, 0x3B, 6), 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::nack_address);
  EXPECT_EQ(rig.imu.calls, 0);
  r = transact(rig.server, rig.bus, i2c_read(2, 0x42, 0x00, 2), 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::ack);
  EXPECT_EQ(rig.server.stats().faults_applied, 1u);

  rig.server.clear_fault({SensorBusId::i2c1, 0x68});
  r = transact(rig.server, rig.bus, i2c_read(3, 0x68, 0x3B, 6), 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::ack);
}

TEST(DeviceFaults, StuckAndNackDataAreReportedAsSuch) {
  Rig rig;
  DeviceFault stuck;
  stuck.stuck = true;
  rig.server.set_fault({SensorBusId::i2c1, 0x68}, stuck);
  auto r = transact(rig.server, rig.bus, i2c_read(1, 0x68, 0x3B, 6), 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::stuck);
  DeviceFault refuse;
  refuse.nack_data = true;
  rig.server.set_fault({SensorBusId::i2c1, 0x42}, refuse);
  r = transact(rig.server, rig.bus, i2c_read(2, 0x42, 0x00, 2), 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::nack_data);
  const ServerStats s = rig.server.stats();
  EXPECT_EQ(s.replies_stuck, 1u);
  EXPECT_EQ(s.replies_nack_data, 1u);
}

TEST(DeviceFaults, ASilentDeviceGetsNoResponseAtAll) {
  Rig rig;
  DeviceFault silent;
  silent.silent = true;
  rig.server.set_fault({SensorBusId::i2c1, 0x68}, silent);
  EXPECT_FALSE(transact(rig.server, rig.bus, i2c_read(1, 0x68, 0x3B, 6), 25));
  EXPECT_TRUE(rig.bus.frames.empty());
  EXPECT_EQ(rig.server.stats().silenced, 1u);
  EXPECT_EQ(rig.imu.calls, 0);
  // The transport hears that no answer will come, to tell the master at once.
  ASSERT_EQ(rig.bus.unanswered.size(), 1u);
  EXPECT_EQ(rig.bus.unanswered[0].node, protocols::sensor_node::flight_controller);
  EXPECT_EQ(rig.bus.unanswered[0].txn, 1);
  EXPECT_EQ(rig.bus.unanswered[0].at_us, 25u);
}

TEST(DeviceFaults, ADelayedResponseLeavesWithItsRequestStampedWithItsDueTime) {
  Rig rig;
  DeviceFault slow;
  slow.response_delay_us = 700;
  rig.server.set_fault({SensorBusId::i2c1, 0x68}, slow);
  const auto r = transact(rig.server, rig.bus, i2c_read(1, 0x68, 0x3B, 6), 1'000);
  ASSERT_TRUE(r) << "in lockstep the response goes back inside the request's receive()";
  EXPECT_EQ(r->status, BusReply::ack);
  ASSERT_EQ(rig.bus.frames.size(), protocols::sensor_frames_for(6));
  for (const FrameQueue::Timed& t : rig.bus.frames) EXPECT_EQ(t.at_us, 1'700u);
  TimeUs due = 0;
  EXPECT_FALSE(rig.server.next_due_us(due)) << "nothing held";
  EXPECT_EQ(rig.imu.calls, 1);
  EXPECT_EQ(rig.server.stats().delayed, 1u);
}

TEST(DeviceFaults, AHeldDelayedResponseLeavesOnlyWhenTimeGetsThere) {
  Rig rig;
  rig.server.set_hold_delayed_responses(true);
  DeviceFault slow;
  slow.response_delay_us = 700;
  rig.server.set_fault({SensorBusId::i2c1, 0x68}, slow);
  EXPECT_FALSE(transact(rig.server, rig.bus, i2c_read(1, 0x68, 0x3B, 6), 1'000));
  TimeUs due = 0;
  ASSERT_TRUE(rig.server.next_due_us(due));
  EXPECT_EQ(due, 1'700u);
  rig.server.advance_to(1'699);
  EXPECT_TRUE(rig.bus.frames.empty());
  rig.server.advance_to(1'700);
  ASSERT_EQ(rig.bus.frames.size(), protocols::sensor_frames_for(6));
  for (const FrameQueue::Timed& t : rig.bus.frames) EXPECT_EQ(t.at_us, 1'700u);
  EXPECT_FALSE(rig.server.next_due_us(due));
  EXPECT_EQ(rig.server.stats().delayed, 1u);
}

TEST(DeviceFaults, HeldResponsesLeaveInDueOrderBeforeALaterFrameIsHandled) {
  Rig rig;
  rig.server.set_hold_delayed_responses(true);
  rig.server.set_response_delay_us(100);
  DeviceFault slower;
  slower.response_delay_us = 400;  // on top of the server's 100
  rig.server.set_fault({SensorBusId::i2c1, 0x42}, slower);
  protocols::CanFrame f[protocols::kSensorMaxFrames];
  protocols::encode_sensor_request(i2c_read(1, 0x42, 0, 1), f, 9);
  rig.server.receive(f[0], 0);  // due 500
  protocols::SensorRequest det = i2c_read(1, 0x68, 0, 1);
  det.node = protocols::sensor_node::detector;
  protocols::encode_sensor_request(det, f, 9);
  rig.server.receive(f[0], 10);  // due 110
  EXPECT_TRUE(rig.bus.frames.empty());
  protocols::SensorRequest later = i2c_read(2, 0x68, 0, 1);
  later.node = protocols::sensor_node::detector;
  protocols::encode_sensor_request(later, f, 9);
  rig.server.receive(f[0], 600);  // first flushes both earlier responses
  ASSERT_EQ(rig.bus.frames.size(), 2u);
  EXPECT_EQ(rig.bus.frames[0].at_us, 110u);
  EXPECT_EQ(rig.bus.frames[1].at_us, 500u);
  rig.server.advance_to(700);
  ASSERT_EQ(rig.bus.frames.size(), 3u);
  EXPECT_EQ(rig.bus.frames[2].at_us, 700u);
}

}  // namespace
}  // namespace rig::sensor_bus
