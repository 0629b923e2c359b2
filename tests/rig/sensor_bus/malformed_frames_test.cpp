// Frames that are not well-formed requests are counted, answered when the
// master would otherwise wait for nothing, and never run a transaction.
#include <gtest/gtest.h>

#include <random>

#include "test_targets.hpp"

namespace rig::sensor_bus {
namespace {

using namespace testing;
using protocols::BusReply;
using protocols::CanFrame;
using protocols::SensorBusId;

CanFrame frame(uint32_t id, bool extended, std::initializer_list<uint8_t> data) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.dlc = static_cast<uint8_t>(data.size());
  size_t i = 0;
  for (uint8_t b : data) f.data[i++] = b;
  return f;
}

struct Rig {
  FrameQueue bus;
  SensorBusServer server{bus};
  RegisterTarget imu{0x68};
  Rig() { EXPECT_TRUE(server.i2c_bus(SensorBusId::i2c1).attach(imu)); }
};

TEST(MalformedFrames, AreCountedByKindAndRunNothing) {
  Rig rig;
  rig.server.receive(frame(0x123, false, {1, 2, 3}), 0);                    // standard id
  CanFrame remote = frame(0x01010000, true, {});
  remote.remote = true;
  rig.server.receive(remote, 0);                                             // remote frame
  rig.server.receive(frame(0x05010000, true, {0}), 0);                       // unknown kind
  rig.server.receive(frame(0x02010000, true, {1, 0x11, 0x68, 0, 0, 0, 0, 0}), 0);  // a response
  rig.server.receive(frame(0x01010100, true, {1, 0x11, 0x68}), 0);           // header, dlc 3
  rig.server.receive(frame(0x01010205, true, {1, 2, 3, 4, 5, 6, 7, 8}), 0);  // continuation, no header
  const ServerStats s = rig.server.stats();
  EXPECT_EQ(s.frames_in, 6u);
  EXPECT_EQ(s.not_sensor_bus, 4u);
  EXPECT_EQ(s.assembly.bad_header, 1u);
  EXPECT_EQ(s.assembly.out_of_order, 1u);
  EXPECT_EQ(s.requests, 0u);
  EXPECT_EQ(rig.imu.calls, 0);
  EXPECT_TRUE(rig.bus.frames.empty()) << "nothing here can be answered";
}

TEST(MalformedFrames, AHeaderWithABadOpOrBusIsAnsweredBadRequest) {
  Rig rig;
  rig.server.receive(frame(0x01010300, true, {9, 0x11, 0x68, 1, 1, 0, 0, 0}), 5);     // op 9
  rig.server.receive(frame(0x01010400, true, {1, 0x21, 0x68, 1, 1, 0, 0, 0}), 5);     // I2C on spi1
  rig.server.receive(frame(0x01010500, true, {1, 0x11, 0x68, 65, 0, 0, 0, 0}), 5);    // tx_len 65
  const ServerStats s = rig.server.stats();
  EXPECT_EQ(s.assembly.bad_header, 3u);
  EXPECT_EQ(s.bad_requests, 3u);
  ASSERT_EQ(rig.bus.frames.size(), 3u);
  const uint8_t txns[] = {3, 4, 5};
  for (size_t i = 0; i < 3; ++i) {
    const CanFrame& f = rig.bus.frames[i].frame;
    EXPECT_EQ(f.id, protocols::sensor_can_id(protocols::SensorFrameKind::response, 1, txns[i], 0));
    EXPECT_EQ(f.data[3], static_cast<uint8_t>(BusReply::bad_request));
    EXPECT_EQ(f.data[4], 0) << "no data with a refusal";
  }
  EXPECT_EQ(rig.imu.calls, 0);
}

TEST(MalformedFrames, ADoubledHeaderOrSegmentRunsTheTransactionOnce) {
  Rig rig;
  protocols::SensorRequest q = i2c_read(4, 0x68, 0x20, 0);
  q.tx_len = 12;
  CanFrame f[protocols::kSensorMaxFrames];
  const size_t n = protocols::encode_sensor_request(q, f, protocols::kSensorMaxFrames);
  ASSERT_EQ(n, 3u);
  rig.server.receive(f[0], 0);
  rig.server.receive(f[0], 0);
  rig.server.receive(f[1], 0);
  rig.server.receive(f[1], 0);
  rig.server.receive(f[2], 0);
  rig.server.receive(f[2], 0);
  rig.server.receive(f[0], 0);
  const ServerStats s = rig.server.stats();
  EXPECT_EQ(rig.imu.calls, 1);
  EXPECT_EQ(s.requests, 1u);
  EXPECT_EQ(s.assembly.duplicate, 4u);
}

TEST(MalformedFrames, ASkippedSegmentAbandonsTheRequestAndTheNextOneStillWorks) {
  Rig rig;
  protocols::SensorRequest q = i2c_read(4, 0x68, 0x20, 0);
  q.tx_len = 20;
  CanFrame f[protocols::kSensorMaxFrames];
  ASSERT_EQ(protocols::encode_sensor_request(q, f, protocols::kSensorMaxFrames), 4u);
  rig.server.receive(f[0], 0);
  rig.server.receive(f[2], 0);  // segment 1 lost
  rig.server.receive(f[3], 0);
  EXPECT_EQ(rig.imu.calls, 0);
  EXPECT_EQ(rig.server.stats().assembly.out_of_order, 2u);
  const auto r = transact(rig.server, rig.bus, i2c_read(5, 0x68, 0x75, 1), 0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, BusReply::ack);
}

TEST(MalformedFrames, ALongStreamOfRandomFramesNeverBreaksTheServer) {
  Rig rig;
  std::mt19937 random(1234);  // the test's own input; any sequence will do
  for (int i = 0; i < 200'000; ++i) {
    CanFrame f;
    f.extended = (random() & 7) != 0;
    f.remote = (random() & 31) == 0;
    const uint32_t kind = (random() & 3) == 0 ? random() & 0x1F : 1;
    f.id = f.extended ? ((kind << 24) | (random() & 0x03FF03u)) : random() & 0x7FF;
    f.dlc = static_cast<uint8_t>(random() % 9);
    for (uint8_t& b : f.data) b = static_cast<uint8_t>(random());
    if (random() % 4 == 0) {  // make some of them plausible headers
      f.data[0] = static_cast<uint8_t>(1 + random() % 4);
      f.data[1] = static_cast<uint8_t>(random() % 2 ? 0x11 : 0x21 + random() % 3);
      f.data[2] = 0x68;
      f.data[3] = static_cast<uint8_t>(random() % 20);
      f.data[4] = static_cast<uint8_t>(random() % 20);
    }
    rig.server.receive(f, static_cast<TimeUs>(i));
  }
  const ServerStats s = rig.server.stats();
  EXPECT_EQ(s.frames_in, 200'000u);
  EXPECT_EQ(s.unencodable, 0u);
  EXPECT_EQ(s.requests, s.replies_ack + s.replies_nack_address + s.replies_nack_data + s.replies_stuck);
  EXPECT_GT(s.requests, 0u);
  EXPECT_GT(s.bad_requests, 0u);
  // Every frame sent back is a well-formed response.
  for (const FrameQueue::Timed& t : rig.bus.frames) {
    protocols::SensorCanId id;
    ASSERT_TRUE(protocols::parse_sensor_can_id(t.frame, id));
    ASSERT_EQ(id.kind, protocols::SensorFrameKind::response);
  }
  // ...and it still serves a real request (after forgetting the random traffic's
  // last transaction id, which might be the one used here).
  rig.server.reset_node(protocols::sensor_node::flight_controller);
  const auto r = transact(rig.server, rig.bus, i2c_read(77, 0x68, 0x00, 2), 300'000);
  ASSERT_TRUE(r);
}

}  // namespace
}  // namespace rig::sensor_bus
