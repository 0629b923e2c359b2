// Sensor-bus faults: each one, configured, strikes the frames or transfers
// it is for and no others, inside its window, is counted, and is named when
// it never struck; the draws are seeded and one fault's stream never moves
// another's. Through the BusBridge and a real server: a lost frame tells
// the master at once (never answered), a late one carries its due time.
#include "rig/trial/bus_fault_injector.hpp"

#include <gtest/gtest.h>

#include "emulators/mpu6050/mpu6050_emulator.hpp"
#include "rig/trial/bus_bridge.hpp"

namespace {

using rig::trial::BusFaultInjector;
using protocols::CanFrame;
using protocols::SensorFrameKind;

constexpr uint8_t kFc = protocols::sensor_node::flight_controller;

CanFrame sensor_frame(SensorFrameKind kind, uint8_t txn, uint8_t segment = 0) {
  CanFrame f;
  f.extended = true;
  f.id = protocols::sensor_can_id(kind, kFc, txn, segment);
  f.dlc = 8;
  return f;
}

uint64_t counter(const BusFaultInjector& inj, const std::string& name) {
  for (const auto& [k, v] : inj.counters())
    if (k == name) return v;
  ADD_FAILURE() << "no counter " << name;
  return 0;
}

TEST(BusFaults, NothingConfiguredPassesEveryFrameAndCountsNothing) {
  BusFaultInjector inj({}, 1);
  for (uint64_t t = 0; t < 1'000'000; t += 1000) {
    const auto a = inj.request_frame(sensor_frame(SensorFrameKind::request, 1), t);
    const auto b = inj.response_frame(sensor_frame(SensorFrameKind::response, 1), t);
    EXPECT_FALSE(a.lost || b.lost);
    EXPECT_EQ(a.delay_us + b.delay_us, 0u);
  }
  EXPECT_TRUE(inj.counters().empty());
  EXPECT_TRUE(inj.not_applied().empty());
}

TEST(BusFaults, BusOffLosesEveryFrameInsideItsWindowOnly) {
  rig::scenario::SensorBusFaults f;
  f.bus_off_windows_s = {{0.2, 0.3}};
  BusFaultInjector inj(f, 1);
  uint64_t lost = 0;
  for (uint64_t t = 0; t < 1'000'000; t += 1000) {
    const bool in = t >= 200'000 && t < 300'000;
    const auto fate = inj.request_frame(sensor_frame(SensorFrameKind::request, 1), t);
    EXPECT_EQ(fate.lost, in) << t;
    lost += fate.lost;
  }
  EXPECT_EQ(lost, 100u);
  EXPECT_DOUBLE_EQ(inj.first_outage_s(), 0.2);
  EXPECT_EQ(counter(inj, "sensor_bus_bus_off_frames"), 100u);
}

TEST(BusFaults, LossIsSeededAndNearItsRate) {
  rig::scenario::SensorBusFaults f;
  f.frame_loss_rate = 0.25;
  auto run = [&](uint64_t seed) {
    BusFaultInjector inj(f, seed);
    std::vector<bool> lost;
    for (int i = 0; i < 4000; ++i) lost.push_back(inj.request_frame(sensor_frame(SensorFrameKind::request, 1), i).lost);
    return lost;
  };
  const auto a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  const auto n = std::count(a.begin(), a.end(), true);
  EXPECT_GT(n, 850);
  EXPECT_LT(n, 1150);
}

TEST(BusFaults, CorruptionNeverLosesAFrameAndCostsWholeRetransmissions) {
  rig::scenario::SensorBusFaults f;
  f.corruption_rate = 0.5;
  BusFaultInjector inj(f, 3);
  const CanFrame fr = sensor_frame(SensorFrameKind::response, 1);
  const uint64_t one = BusFaultInjector::frame_time_us(fr) + 20;  // 131 us frame + 20 us error frame
  EXPECT_EQ(BusFaultInjector::frame_time_us(fr), 131u);
  uint64_t hit = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto fate = inj.response_frame(fr, i);
    EXPECT_FALSE(fate.lost);
    EXPECT_EQ(fate.delay_us % one, 0u);
    hit += fate.delay_us > 0;
  }
  EXPECT_EQ(counter(inj, "sensor_bus_frames_corrupted"), hit);
  EXPECT_GT(counter(inj, "sensor_bus_retransmissions"), hit);  // some needed a second try
}

TEST(BusFaults, OneFaultsStreamDoesNotMoveAnothers) {
  rig::scenario::SensorBusFaults only_loss;
  only_loss.frame_loss_rate = 0.1;
  rig::scenario::SensorBusFaults both = only_loss;
  both.corruption_rate = 0.3;
  BusFaultInjector a(only_loss, 5), b(both, 5);
  for (int i = 0; i < 2000; ++i) {
    const CanFrame fr = sensor_frame(SensorFrameKind::request, static_cast<uint8_t>(i));
    EXPECT_EQ(a.request_frame(fr, i).lost, b.request_frame(fr, i).lost) << i;
  }
}

TEST(BusFaults, DelayStrikesResponseHeadersOnly) {
  rig::scenario::SensorBusFaults f;
  f.frame_delay_rate = 1.0;
  f.frame_delay_us = 3000;
  BusFaultInjector inj(f, 1);
  EXPECT_EQ(inj.request_frame(sensor_frame(SensorFrameKind::request, 1), 0).delay_us, 0u);
  EXPECT_EQ(inj.response_frame(sensor_frame(SensorFrameKind::response, 1, 0), 0).delay_us, 3000u);
  EXPECT_EQ(inj.response_frame(sensor_frame(SensorFrameKind::response, 1, 1), 0).delay_us, 0u);
  EXPECT_EQ(counter(inj, "sensor_bus_responses_delayed"), 1u);
}

TEST(BusFaults, BabblerWinsArbitrationByItsIdentifier) {
  const CanFrame req = sensor_frame(SensorFrameKind::request, 1);   // base id 0x040
  const CanFrame resp = sensor_frame(SensorFrameKind::response, 1);  // base id 0x080
  EXPECT_TRUE(BusFaultInjector::beats(0x040, req));  // tie: the standard frame wins
  EXPECT_FALSE(BusFaultInjector::beats(0x041, req));
  EXPECT_TRUE(BusFaultInjector::beats(0x041, resp));
  EXPECT_FALSE(BusFaultInjector::beats(0x081, resp));
}

TEST(BusFaults, SaturatingBabblerBlocksWhatItBeatsAndALowerOneDelays) {
  rig::scenario::SensorBusFaults f;
  f.babbling.id = 0x060;  // beats responses, not requests
  f.babbling.rate_hz = 10000;  // 111 us frames: 1.1 of the bus
  f.babbling.windows_s = {{0.0, 0.5}};
  BusFaultInjector inj(f, 1);
  EXPECT_FALSE(inj.request_frame(sensor_frame(SensorFrameKind::request, 1), 1000).lost);
  EXPECT_TRUE(inj.response_frame(sensor_frame(SensorFrameKind::response, 1), 1000).lost);
  EXPECT_FALSE(inj.response_frame(sensor_frame(SensorFrameKind::response, 1), 600'000).lost);
  EXPECT_EQ(counter(inj, "sensor_bus_babble_blocked_frames"), 1u);

  f.babbling.rate_hz = 4500;  // half the bus: about one frame in two waits for a babble frame
  BusFaultInjector half(f, 1);
  uint64_t delayed = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto fate = half.response_frame(sensor_frame(SensorFrameKind::response, 1), 1000 + i);
    EXPECT_FALSE(fate.lost);
    if (fate.delay_us > 0) {
      EXPECT_EQ(fate.delay_us, 111u);
      ++delayed;
    }
  }
  EXPECT_GT(delayed, 850u);
  EXPECT_LT(delayed, 1150u);
  EXPECT_EQ(counter(half, "sensor_bus_babble_frames_hit"), delayed);
}

TEST(BusFaults, BabblerThatBeatsNothingIsNamedAsNeverApplied) {
  rig::scenario::SensorBusFaults f;
  f.babbling.id = 0x7FF;
  f.babbling.rate_hz = 10000;
  f.babbling.windows_s = {{0.0, 1.0}};
  BusFaultInjector inj(f, 1);
  for (int i = 0; i < 100; ++i) {
    EXPECT_FALSE(inj.request_frame(sensor_frame(SensorFrameKind::request, 1), i * 1000).lost);
    EXPECT_FALSE(inj.response_frame(sensor_frame(SensorFrameKind::response, 1), i * 1000).lost);
  }
  EXPECT_EQ(inj.not_applied(), std::vector<std::string>{"sensor_bus.faults.babbling"});
}

protocols::SensorRequest i2c_read(uint8_t address) {
  protocols::SensorRequest q;
  q.node = kFc;
  q.op = protocols::SensorOp::i2c_transfer;
  q.bus = protocols::SensorBusId::i2c1;
  q.address = address;
  q.tx_len = 1;
  q.tx[0] = 0x75;
  q.rx_len = 1;
  return q;
}

TEST(BusFaults, I2cStuckNackAndStretchStrikeTheirDeviceInTheirWindows) {
  rig::scenario::SensorBusFaults f;
  f.i2c.address = 0x68;
  f.i2c.stuck_windows_s = {{0.1, 0.2}};
  f.i2c.clock_stretch_windows_s = {{0.3, 0.4}};
  f.i2c.clock_stretch_us = 4000;
  BusFaultInjector inj(f, 1);
  EXPECT_FALSE(inj.fault_for(i2c_read(0x68), 50'000).any());
  EXPECT_TRUE(inj.fault_for(i2c_read(0x68), 150'000).stuck);
  EXPECT_FALSE(inj.fault_for(i2c_read(0x42), 150'000).any());  // another device
  EXPECT_EQ(inj.fault_for(i2c_read(0x68), 350'000).response_delay_us, 4000u);
  auto spi = i2c_read(0x68);
  spi.op = protocols::SensorOp::spi_transfer;
  spi.bus = protocols::SensorBusId::spi1;
  EXPECT_FALSE(inj.fault_for(spi, 150'000).any());
  EXPECT_EQ(counter(inj, "sensor_bus_i2c_stuck_transfers"), 1u);
  EXPECT_DOUBLE_EQ(inj.first_outage_s(), 0.15);
  EXPECT_EQ(counter(inj, "sensor_bus_i2c_stretched_transfers"), 1u);

  rig::scenario::SensorBusFaults n;
  n.i2c.nack_rate = 1.0;  // address 0: every device
  BusFaultInjector nack(n, 1);
  EXPECT_TRUE(nack.fault_for(i2c_read(0x42), 0).nack_address);
  EXPECT_EQ(counter(nack, "sensor_bus_i2c_nacks"), 1u);
}

// A real server with an MPU6050 behind the bridge, as the trial wires it.
struct Rig {
  emulators::mpu6050::Mpu6050Emulator imu{1};
  rig::trial::BusBridge bridge;
  rig::sensor_bus::SensorBusServer server{bridge};
  std::optional<BusFaultInjector> faults;
  explicit Rig(const rig::scenario::SensorBusFaults& f) {
    server.i2c_bus(protocols::SensorBusId::i2c1).attach(imu);
    bridge.attach(server);
    faults.emplace(f, 1);
    bridge.set_faults(&*faults);
    server.set_transaction_faults(&*faults);
  }
  // One WHO_AM_I read at now_us: its replies.
  rig::process::BusReplies read_who_am_i(uint64_t now_us, uint8_t txn) {
    auto q = i2c_read(0x68);
    q.txn = txn;
    CanFrame frames[protocols::kSensorMaxFrames];
    const size_t n = protocols::encode_sensor_request(q, frames, protocols::kSensorMaxFrames);
    rig::process::BusReplies all;
    auto handler = bridge.handler();
    for (size_t i = 0; i < n; ++i) {
      rig::process::BusReplies r;
      handler(1, now_us, frames[i], r);
      all.frames.insert(all.frames.end(), r.frames.begin(), r.frames.end());
      all.due_us = std::max(all.due_us, r.due_us);
    }
    return all;
  }
};

protocols::SensorResponse assemble(const rig::process::BusReplies& r, uint8_t txn) {
  protocols::SensorResponseAssembler a(kFc);
  auto q = i2c_read(0x68);
  q.txn = txn;
  a.expect(q);
  for (const auto& f : r.frames)
    if (a.push(f)) return a.response();
  ADD_FAILURE() << "no complete response";
  return {};
}

TEST(BusFaults, ThroughTheBridgeALostFrameIsNeverAnsweredAndALateOneIsDue) {
  rig::scenario::SensorBusFaults f;
  f.bus_off_windows_s = {{0.1, 0.2}};
  f.frame_delay_rate = 1.0;
  f.frame_delay_us = 2500;
  f.i2c.stuck_windows_s = {{0.3, 0.4}};
  Rig rig(f);
  const auto clean = rig.read_who_am_i(50'000, 1);
  EXPECT_EQ(clean.due_us, 52'500u);  // the response held back by frame_delay_us
  const auto ok = assemble(clean, 1);
  EXPECT_EQ(ok.status, protocols::BusReply::ack);
  EXPECT_EQ(ok.rx[0], 0x68);

  const uint64_t requests_before = rig.server.stats().requests;
  const auto off = rig.read_who_am_i(150'000, 2);
  EXPECT_TRUE(off.frames.empty());
  EXPECT_EQ(off.due_us, protocols::lockstep::kBusReplyNever);
  EXPECT_EQ(rig.server.stats().requests, requests_before);  // the server never saw it

  const auto stuck = rig.read_who_am_i(350'000, 3);
  EXPECT_EQ(assemble(stuck, 3).status, protocols::BusReply::stuck);
}

TEST(BusFaults, ThroughTheBridgeCorruptionMakesTheResponseLateNeverWrong) {
  rig::scenario::SensorBusFaults f;
  f.corruption_rate = 0.9;
  Rig rig(f);
  uint64_t late = 0;
  for (uint8_t txn = 0; txn < 50; ++txn) {
    const uint64_t t = 10'000ull * (txn + 1);
    const auto r = rig.read_who_am_i(t, txn);
    const auto resp = assemble(r, txn);
    EXPECT_EQ(resp.status, protocols::BusReply::ack);
    EXPECT_EQ(resp.rx[0], 0x68);
    if (r.due_us > t) ++late;
  }
  EXPECT_GT(late, 40u);
}

}  // namespace
