#include "protocols/sensor_bus.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "golden_vectors.hpp"
#include "protocols/candump_log.hpp"

namespace {

using namespace protocols;

std::vector<CanFrame> frames_of(const std::vector<std::string>& lines) {
  std::vector<CanFrame> frames;
  for (const auto& line : lines) {
    CandumpRecord r;
    const CandumpParse p = parse_candump_line(line.data(), line.size(), r);
    EXPECT_EQ(p.error, CandumpError::ok) << line << " at offset " << p.offset;
    frames.push_back(r.frame);
  }
  return frames;
}

std::vector<CanFrame> encode(const SensorRequest& r) {
  std::vector<CanFrame> out(kSensorMaxFrames);
  out.resize(encode_sensor_request(r, out.data(), out.size()));
  return out;
}

std::vector<CanFrame> encode(const SensorResponse& r) {
  std::vector<CanFrame> out(kSensorMaxFrames);
  out.resize(encode_sensor_response(r, out.data(), out.size()));
  return out;
}

SensorRequest i2c_read(uint8_t txn, uint8_t addr, uint8_t reg, uint8_t n, SensorBusId bus = SensorBusId::i2c1) {
  SensorRequest r;
  r.node = sensor_node::flight_controller;
  r.txn = txn;
  r.op = SensorOp::i2c_transfer;
  r.bus = bus;
  r.address = addr;
  r.tx_len = 1;
  r.tx[0] = reg;
  r.rx_len = n;
  return r;
}

SensorRequest nrf_write(uint8_t txn) {
  SensorRequest r;
  r.node = sensor_node::flight_controller;
  r.txn = txn;
  r.op = SensorOp::spi_transfer;
  r.bus = SensorBusId::spi1;
  r.address = 0;
  r.tx_len = r.rx_len = 33;
  r.tx[0] = 0xA0;  // W_TX_PAYLOAD
  for (int i = 0; i < 32; ++i) r.tx[1 + i] = static_cast<uint8_t>(i);
  return r;
}

SensorResponse ack(const SensorRequest& req, std::vector<uint8_t> rx) {
  SensorResponse r;
  r.node = req.node;
  r.txn = req.txn;
  r.op = req.op;
  r.bus = req.bus;
  r.address = req.address;
  r.status = BusReply::ack;
  r.rx_len = static_cast<uint8_t>(rx.size());
  for (size_t i = 0; i < rx.size(); ++i) r.rx[i] = rx[i];
  return r;
}

const std::vector<uint8_t> kMpuBurst = {0x01, 0x02, 0xFF, 0x9C, 0x40, 0x00, 0x0B,
                                        0xB8, 0x00, 0x10, 0xFF, 0xF0, 0x00, 0x05};

std::vector<uint8_t> px4flow_bytes() {
  std::vector<uint8_t> v;
  for (int i = 0; i < 26; ++i) v.push_back(static_cast<uint8_t>(0x30 + i));
  return v;
}

TEST(SensorBus, CanIdLayoutReadsInCandump) {
  EXPECT_EQ(sensor_can_id(SensorFrameKind::request, 0x01, 0x07, 0x00), 0x01010700u);
  EXPECT_EQ(sensor_can_id(SensorFrameKind::response, 0x02, 0xFF, 0x08), 0x0202FF08u);
  CanFrame f;
  f.extended = true;
  f.id = 0x0202FF08u;
  SensorCanId id;
  ASSERT_TRUE(parse_sensor_can_id(f, id));
  EXPECT_EQ(id.kind, SensorFrameKind::response);
  EXPECT_EQ(id.node, 2);
  EXPECT_EQ(id.txn, 0xFF);
  EXPECT_EQ(id.segment, 8);
  f.extended = false;
  f.id = 0x123;
  EXPECT_FALSE(parse_sensor_can_id(f, id));
  f.extended = true;
  f.id = 0x03010700u;  // unknown kind
  EXPECT_FALSE(parse_sensor_can_id(f, id));
  f.id = 0x01010700u;
  f.remote = true;
  EXPECT_FALSE(parse_sensor_can_id(f, id));
}

TEST(SensorBus, FrameCountsForTheLongTransactions) {
  EXPECT_EQ(sensor_frames_for(0), 1u);
  EXPECT_EQ(sensor_frames_for(3), 1u);
  EXPECT_EQ(sensor_frames_for(4), 2u);
  EXPECT_EQ(sensor_frames_for(11), 2u);
  EXPECT_EQ(sensor_frames_for(14), 3u);  // MPU6050 burst
  EXPECT_EQ(sensor_frames_for(26), 4u);  // PX4Flow frame
  EXPECT_EQ(sensor_frames_for(33), 5u);  // nRF24L01 W_TX_PAYLOAD
  EXPECT_EQ(sensor_frames_for(64), 9u);
  EXPECT_EQ(encode(nrf_write(8)).size(), 5u);
}

TEST(SensorBus, EncodersMatchGoldenCandumpLog) {
  const auto golden = golden::load_candump("sensor_bus.candump");
  auto expect_frames = [&](const char* name, const std::vector<CanFrame>& got) {
    const auto want = frames_of(golden::get(golden, name));
    ASSERT_EQ(got.size(), want.size()) << name;
    for (size_t i = 0; i < want.size(); ++i) EXPECT_TRUE(got[i] == want[i]) << name << " frame " << i;
  };
  const auto mpu = i2c_read(0x07, 0x68, 0x3B, 14);
  expect_frames("mpu6050_burst_read_request", encode(mpu));
  expect_frames("mpu6050_burst_read_response", encode(ack(mpu, kMpuBurst)));

  const auto nrf = nrf_write(0x08);
  std::vector<uint8_t> nrf_status(33, 0);
  nrf_status[0] = 0x0E;
  expect_frames("nrf24_w_tx_payload_request", encode(nrf));
  expect_frames("nrf24_w_tx_payload_response", encode(ack(nrf, nrf_status)));

  const auto flow = i2c_read(0x09, 0x42, 0x16, 26, SensorBusId::i2c2);
  expect_frames("px4flow_frame_request", encode(flow));
  expect_frames("px4flow_frame_response", encode(ack(flow, px4flow_bytes())));

  SensorRequest ranger = i2c_read(0x0A, 0x70, 0x51, 0);
  expect_frames("ranger_absent_request", encode(ranger));
  SensorResponse nack = ack(ranger, {});
  nack.status = BusReply::nack_address;
  expect_frames("ranger_absent_response", encode(nack));

  SensorRequest ce;
  ce.node = sensor_node::flight_controller;
  ce.txn = 0x0B;
  ce.op = SensorOp::gpio_write;
  ce.bus = SensorBusId::gpio;
  ce.address = 0;  // hal::Pin::radio_ce
  ce.tx_len = 1;
  ce.tx[0] = 1;
  expect_frames("radio_ce_high_request", encode(ce));
  expect_frames("radio_ce_high_response", encode(ack(ce, {})));

  SensorRequest irq;
  irq.node = sensor_node::flight_controller;
  irq.txn = 0x0C;
  irq.op = SensorOp::gpio_read;
  irq.bus = SensorBusId::gpio;
  irq.address = 1;  // hal::Pin::radio_irq
  irq.rx_len = 1;
  expect_frames("radio_irq_read_request", encode(irq));
  expect_frames("radio_irq_read_response", encode(ack(irq, {0})));

  SensorRequest sccb;
  sccb.node = sensor_node::detector;
  sccb.txn = 0;
  sccb.op = SensorOp::i2c_transfer;
  sccb.bus = SensorBusId::i2c1;
  sccb.address = 0x21;  // OV7670
  sccb.tx_len = 2;
  sccb.tx[0] = 0x12;  // COM7
  sccb.tx[1] = 0x80;  // reset
  expect_frames("ov7670_reset_request", encode(sccb));
  expect_frames("ov7670_reset_response", encode(ack(sccb, {})));
}

TEST(SensorBus, RequestAndResponseRoundTripThroughTheAssemblers) {
  SensorRequestAssembler server;
  SensorResponseAssembler fc(sensor_node::flight_controller);
  std::vector<SensorRequest> requests = {i2c_read(1, 0x68, 0x3B, 14), nrf_write(2),
                                         i2c_read(3, 0x42, 0x16, 26, SensorBusId::i2c3)};
  SensorRequest big;
  big.node = 1;
  big.txn = 4;
  big.op = SensorOp::i2c_transfer;
  big.bus = SensorBusId::i2c2;
  big.address = 0x50;
  big.tx_len = 64;
  big.rx_len = 64;
  for (int i = 0; i < 64; ++i) big.tx[i] = static_cast<uint8_t>(255 - i);
  requests.push_back(big);
  for (const auto& req : requests) {
    const auto frames = encode(req);
    ASSERT_FALSE(frames.empty());
    for (size_t i = 0; i < frames.size(); ++i)
      EXPECT_EQ(server.push(frames[i]), i + 1 == frames.size()) << "txn " << int(req.txn) << " frame " << i;
    const SensorRequest& got = server.request();
    EXPECT_EQ(got.node, req.node);
    EXPECT_EQ(got.txn, req.txn);
    EXPECT_EQ(got.op, req.op);
    EXPECT_EQ(got.bus, req.bus);
    EXPECT_EQ(got.address, req.address);
    EXPECT_EQ(got.rx_len, req.rx_len);
    ASSERT_EQ(got.tx_len, req.tx_len);
    for (int i = 0; i < req.tx_len; ++i) EXPECT_EQ(got.tx[i], req.tx[i]);

    std::vector<uint8_t> rx(req.rx_len);
    for (size_t i = 0; i < rx.size(); ++i) rx[i] = static_cast<uint8_t>(i * 7 + req.txn);
    fc.expect(req);
    const auto reply = encode(ack(req, rx));
    for (size_t i = 0; i < reply.size(); ++i) EXPECT_EQ(fc.push(reply[i]), i + 1 == reply.size());
    EXPECT_EQ(fc.response().status, BusReply::ack);
    ASSERT_EQ(fc.response().rx_len, req.rx_len);
    for (size_t i = 0; i < rx.size(); ++i) EXPECT_EQ(fc.response().rx[i], rx[i]);
    EXPECT_FALSE(fc.waiting());
  }
  EXPECT_EQ(server.stats().completed, 4u);
  EXPECT_EQ(fc.stats().completed, 4u);
}

TEST(SensorBus, EncodersRejectInconsistentTransactions) {
  CanFrame out[kSensorMaxFrames];
  SensorRequest r = i2c_read(1, 0x68, 0x3B, 14);
  r.bus = SensorBusId::spi1;  // I2C op on an SPI bus
  EXPECT_EQ(encode_sensor_request(r, out, kSensorMaxFrames), 0u);
  r = i2c_read(1, 0x80, 0x3B, 14);  // 8-bit address
  EXPECT_EQ(encode_sensor_request(r, out, kSensorMaxFrames), 0u);
  r = nrf_write(1);
  r.rx_len = 1;  // SPI is full duplex
  EXPECT_EQ(encode_sensor_request(r, out, kSensorMaxFrames), 0u);
  r = i2c_read(1, 0x68, 0x3B, 65);
  EXPECT_EQ(encode_sensor_request(r, out, kSensorMaxFrames), 0u);
  r = nrf_write(1);
  EXPECT_EQ(encode_sensor_request(r, out, 4), 0u) << "33 bytes need 5 frames";
  SensorResponse resp = ack(i2c_read(1, 0x68, 0x3B, 0), {});
  resp.status = BusReply::nack_data;
  resp.rx_len = 2;  // a NACK carries no data
  EXPECT_EQ(encode_sensor_response(resp, out, kSensorMaxFrames), 0u);
  resp.status = BusReply::timeout;  // never on the wire
  resp.rx_len = 0;
  EXPECT_EQ(encode_sensor_response(resp, out, kSensorMaxFrames), 0u);
}

TEST(SensorRequestAssembler, ForeignFramesAreCounted) {
  SensorRequestAssembler server(sensor_node::flight_controller);
  CanFrame std_frame;
  std_frame.id = 0x123;
  std_frame.dlc = 8;
  EXPECT_FALSE(server.push(std_frame));
  auto frames = encode(i2c_read(1, 0x68, 0x3B, 14));
  CanFrame response_kind = frames[0];
  response_kind.id = sensor_can_id(SensorFrameKind::response, 1, 1, 0);
  EXPECT_FALSE(server.push(response_kind));
  CanFrame other_node = frames[0];
  other_node.id = sensor_can_id(SensorFrameKind::request, sensor_node::detector, 1, 0);
  EXPECT_FALSE(server.push(other_node));
  CanFrame remote = frames[0];
  remote.remote = true;
  EXPECT_FALSE(server.push(remote));
  EXPECT_EQ(server.stats().foreign, 4u);
  EXPECT_TRUE(server.push(frames[0]));
}

TEST(SensorRequestAssembler, DuplicateAndOutOfOrderSegments) {
  SensorRequestAssembler server;
  const auto frames = encode(nrf_write(5));  // 5 frames
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_FALSE(server.push(frames[0]));
  EXPECT_FALSE(server.push(frames[0]));  // duplicate header
  EXPECT_FALSE(server.push(frames[1]));
  EXPECT_FALSE(server.push(frames[1]));  // duplicate segment
  EXPECT_EQ(server.stats().duplicate, 2u);
  EXPECT_FALSE(server.push(frames[3]));  // skips segment 2
  EXPECT_EQ(server.stats().out_of_order, 1u);
  EXPECT_FALSE(server.in_progress()) << "a gap abandons the request";
  EXPECT_FALSE(server.push(frames[4]));  // continuation without a header
  EXPECT_EQ(server.stats().out_of_order, 2u);
  EXPECT_EQ(server.stats().completed, 0u);

  // The master retries with a new transaction id; that one completes.
  const auto retry = encode(nrf_write(6));
  bool done = false;
  for (const auto& f : retry) done = server.push(f);
  EXPECT_TRUE(done);
  // A doubled last frame, and a replayed header of the completed request,
  // must not run the transaction again.
  EXPECT_FALSE(server.push(retry.back()));
  EXPECT_FALSE(server.push(retry.front()));
  EXPECT_EQ(server.stats().duplicate, 4u);
  EXPECT_EQ(server.stats().completed, 1u);
}

TEST(SensorRequestAssembler, NewHeaderAbortsAnIncompleteRequest) {
  SensorRequestAssembler server;
  const auto first = encode(nrf_write(1));
  const auto second = encode(i2c_read(2, 0x68, 0x75, 1));
  EXPECT_FALSE(server.push(first[0]));
  EXPECT_FALSE(server.push(first[1]));
  EXPECT_TRUE(server.push(second[0]));
  EXPECT_EQ(server.stats().aborted, 1u);
  EXPECT_EQ(server.request().txn, 2);
  EXPECT_FALSE(server.push(first[2]));  // leftovers of the aborted one
  EXPECT_EQ(server.stats().out_of_order, 1u);
}

TEST(SensorRequestAssembler, ADifferentHeaderWithTheSameIdsStartsOver) {
  // Not a duplicate: a stray header that happens to reuse the txn must not
  // swallow the real request.
  SensorRequestAssembler server;
  auto stray = encode(nrf_write(9));
  stray[0].data[5] = 0x55;
  const auto real = encode(nrf_write(9));
  EXPECT_FALSE(server.push(stray[0]));
  EXPECT_FALSE(server.push(stray[1]));
  bool done = false;
  for (const auto& f : real) done = server.push(f);
  EXPECT_TRUE(done);
  EXPECT_EQ(server.request().tx[0], 0xA0);
  EXPECT_EQ(server.stats().aborted, 1u);
  EXPECT_EQ(server.stats().duplicate, 0u);
}

TEST(SensorRequestAssembler, BadHeadersAndSegmentsAreCounted) {
  SensorRequestAssembler server;
  auto frames = encode(nrf_write(1));
  CanFrame h = frames[0];
  h.dlc = 7;
  EXPECT_FALSE(server.push(h));
  h = frames[0];
  h.data[0] = 9;  // unknown op
  EXPECT_FALSE(server.push(h));
  h = frames[0];
  h.data[1] = 0x14;  // no I2C4 / unknown bus
  EXPECT_FALSE(server.push(h));
  h = frames[0];
  h.data[3] = 65;  // tx_len above the maximum
  h.data[4] = 65;
  EXPECT_FALSE(server.push(h));
  EXPECT_EQ(server.stats().bad_header, 4u);
  EXPECT_FALSE(server.push(frames[0]));
  CanFrame seg = frames[1];
  seg.dlc = 5;  // continuation must carry 8 while more than 8 remain
  EXPECT_FALSE(server.push(seg));
  EXPECT_EQ(server.stats().bad_segment, 1u);
  EXPECT_FALSE(server.in_progress());
  SensorRequestAssembler gpio;
  SensorRequest w;
  w.node = 1;
  w.op = SensorOp::gpio_write;
  w.bus = SensorBusId::gpio;
  w.tx_len = 1;
  w.tx[0] = 1;
  auto wf = encode(w);
  wf[0].data[5] = 2;  // a level is 0 or 1
  EXPECT_FALSE(gpio.push(wf[0]));
  EXPECT_EQ(gpio.stats().bad_header, 1u);
}

TEST(SensorResponseAssembler, OnlyTheAwaitedTransactionIsDelivered) {
  SensorResponseAssembler fc(sensor_node::flight_controller);
  const auto req1 = i2c_read(1, 0x68, 0x3B, 14);
  const auto req2 = i2c_read(2, 0x68, 0x3B, 14);
  const auto late = encode(ack(req1, kMpuBurst));
  const auto reply = encode(ack(req2, kMpuBurst));

  EXPECT_FALSE(fc.push(reply[0]));  // nothing awaited yet
  EXPECT_EQ(fc.stats().unexpected_txn, 1u);
  fc.expect(req1);
  fc.cancel();  // timed out
  fc.expect(req2);
  for (const auto& f : late) EXPECT_FALSE(fc.push(f));  // the answer to txn 1 arrives late
  EXPECT_EQ(fc.stats().unexpected_txn, 4u);

  CanFrame other = reply[0];
  other.id = sensor_can_id(SensorFrameKind::response, sensor_node::detector, 2, 0);
  EXPECT_FALSE(fc.push(other));
  CanFrame request_kind = reply[0];
  request_kind.id = sensor_can_id(SensorFrameKind::request, 1, 2, 0);
  EXPECT_FALSE(fc.push(request_kind));
  EXPECT_EQ(fc.stats().foreign, 2u);

  EXPECT_FALSE(fc.push(reply[1]));  // continuation before the header
  EXPECT_EQ(fc.stats().out_of_order, 1u);
  EXPECT_FALSE(fc.push(reply[0]));
  EXPECT_FALSE(fc.push(reply[0]));  // doubled header
  EXPECT_FALSE(fc.push(reply[1]));
  EXPECT_FALSE(fc.push(reply[1]));  // doubled segment
  EXPECT_EQ(fc.stats().duplicate, 2u);
  EXPECT_TRUE(fc.push(reply[2]));
  EXPECT_EQ(fc.response().rx[13], 0x05);
  EXPECT_FALSE(fc.push(reply[2]));  // after completion
  EXPECT_EQ(fc.stats().duplicate, 3u);
  EXPECT_EQ(fc.stats().completed, 1u);
}

TEST(SensorResponseAssembler, ADifferentHeaderForTheAwaitedTxnStartsOver) {
  SensorResponseAssembler fc(1);
  const auto req = i2c_read(4, 0x68, 0x3B, 14);
  fc.expect(req);
  auto stray = encode(ack(req, kMpuBurst));
  stray[0].data[5] ^= 0xFF;
  const auto real = encode(ack(req, kMpuBurst));
  EXPECT_FALSE(fc.push(stray[0]));
  bool done = false;
  for (const auto& f : real) done = fc.push(f);
  EXPECT_TRUE(done);
  EXPECT_EQ(fc.response().rx[0], kMpuBurst[0]);
  EXPECT_EQ(fc.stats().aborted, 1u);
}

TEST(SensorResponseAssembler, ResponsesMustEchoTheRequest) {
  SensorResponseAssembler fc(1);
  const auto req = i2c_read(3, 0x68, 0x3B, 14);
  fc.expect(req);
  auto reply = encode(ack(req, kMpuBurst));
  CanFrame h = reply[0];
  h.data[2] = 0x69;  // another address
  EXPECT_FALSE(fc.push(h));
  h = reply[0];
  h.data[4] = 13;  // not the length asked for
  EXPECT_FALSE(fc.push(h));
  h = reply[0];
  h.data[3] = 0x20;  // not a wire status
  EXPECT_FALSE(fc.push(h));
  EXPECT_EQ(fc.stats().bad_header, 3u);
  EXPECT_TRUE(fc.waiting());

  // A NACK completes in one frame with no data.
  SensorResponse nack = ack(req, {});
  nack.status = BusReply::nack_address;
  const auto nf = encode(nack);
  ASSERT_EQ(nf.size(), 1u);
  EXPECT_TRUE(fc.push(nf[0]));
  EXPECT_EQ(fc.response().status, BusReply::nack_address);
  EXPECT_EQ(fc.response().rx_len, 0);
}

TEST(SensorBus, ReplyValuesMirrorTheEmulatorsReply) {
  // emulators::bus::Reply: ack, nack_address, nack_data, stuck (0..3).
  EXPECT_EQ(static_cast<uint8_t>(BusReply::ack), 0);
  EXPECT_EQ(static_cast<uint8_t>(BusReply::nack_address), 1);
  EXPECT_EQ(static_cast<uint8_t>(BusReply::nack_data), 2);
  EXPECT_EQ(static_cast<uint8_t>(BusReply::stuck), 3);
  EXPECT_FALSE(is_wire_reply(static_cast<uint8_t>(BusReply::timeout)));
}

}  // namespace

namespace {

TEST(SensorBusMotorReport, EncoderMatchesGoldenAndDecodesBack) {
  const auto golden = golden::load_candump("sensor_bus.candump");
  const auto want = frames_of(golden::get(golden, "fc_motor_report"));
  ASSERT_EQ(want.size(), 1u);
  MotorReport r;
  r.node = sensor_node::flight_controller;
  r.sequence = 0x2A;
  r.pulse_us[0] = 1000;
  r.pulse_us[1] = 1500;
  r.pulse_us[2] = 2000;
  r.pulse_us[3] = 0;
  const CanFrame f = encode_motor_report(r);
  EXPECT_TRUE(f == want[0]);
  MotorReport back;
  ASSERT_TRUE(decode_motor_report(want[0], back));
  EXPECT_EQ(back.node, 1);
  EXPECT_EQ(back.sequence, 0x2A);
  EXPECT_EQ(back.pulse_us[0], 1000);
  EXPECT_EQ(back.pulse_us[1], 1500);
  EXPECT_EQ(back.pulse_us[2], 2000);
  EXPECT_EQ(back.pulse_us[3], 0);
  // Not a sensor-bus transaction frame: the assemblers leave it alone.
  SensorCanId id;
  EXPECT_FALSE(parse_sensor_can_id(f, id));
}

TEST(SensorBusMotorReport, RefusesWhatIsNotOne) {
  MotorReport out;
  CanFrame f = encode_motor_report(MotorReport{});
  CanFrame g = f;
  g.dlc = 7;
  EXPECT_FALSE(decode_motor_report(g, out));
  g = f;
  g.extended = false;
  g.id = 0x123;
  EXPECT_FALSE(decode_motor_report(g, out));
  g = f;
  g.remote = true;
  EXPECT_FALSE(decode_motor_report(g, out));
  g = f;
  g.id |= 0x01;  // segment 1
  EXPECT_FALSE(decode_motor_report(g, out));
  g = f;
  g.id = 0x01010700u;  // a request header's id
  EXPECT_FALSE(decode_motor_report(g, out));
  EXPECT_TRUE(decode_motor_report(f, out));
}

}  // namespace
