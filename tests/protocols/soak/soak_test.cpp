// Random-bytes soak: valid frames separated by seeded garbage (random bytes,
// bare sync pairs, fake headers, truncated real frames). Every decoder must
// deliver every valid frame, in order and intact, and nothing else. The seed
// is fixed, so a failure reproduces; std::mt19937's raw output is defined by
// the standard, so the streams are the same on every platform.
#include <gtest/gtest.h>

#include <bit>
#include <climits>
#include <cstdint>
#include <random>
#include <vector>

#include "protocols/can_record.hpp"
#include "protocols/candump_log.hpp"
#include "protocols/detector_link.hpp"
#include "protocols/sensor_bus.hpp"
#include "protocols/telemetry.hpp"

namespace {

using namespace protocols;

class Rng {
 public:
  explicit Rng(uint32_t seed) : engine_(seed) {}
  uint32_t next() { return static_cast<uint32_t>(engine_()); }
  uint32_t below(uint32_t n) { return next() % n; }
  uint8_t byte() { return static_cast<uint8_t>(next()); }
  float any_float() { return std::bit_cast<float>(next()); }

 private:
  std::mt19937 engine_;
};

// Garbage that stresses resynchronisation: random bytes, sync pairs, headers
// announcing a frame that never comes, and cut-off real frames.
void add_garbage(Rng& rng, std::vector<uint8_t>& out, uint8_t sync0, uint8_t sync1,
                 const std::vector<uint8_t>& a_real_frame) {
  const uint32_t kind = rng.below(5);
  if (kind == 0) return;  // back to back
  if (kind == 1) {
    const uint32_t n = rng.below(40);
    for (uint32_t i = 0; i < n; ++i) out.push_back(rng.byte());
  } else if (kind == 2) {
    out.push_back(sync0);
    out.push_back(sync1);
    if (rng.below(2)) out.push_back(rng.byte());
  } else if (kind == 3) {
    // A header that passes every check, so the decoder waits for its payload.
    const size_t cut = 5 + rng.below(static_cast<uint32_t>(a_real_frame.size() - 6));
    out.insert(out.end(), a_real_frame.begin(), a_real_frame.begin() + static_cast<long>(cut));
  } else {
    const uint32_t n = rng.below(8);
    for (uint32_t i = 0; i < n; ++i) out.push_back(rng.below(2) ? sync0 : rng.byte());
  }
}

LgmdResult random_result(Rng& rng, uint32_t seq) {
  LgmdResult r;
  r.seq = seq;
  r.capture_time_us = (static_cast<uint64_t>(rng.next()) << 32) | rng.next();
  r.u_potential = rng.any_float();
  r.d_potential = rng.any_float();
  r.l_potential = rng.any_float();
  r.r_potential = rng.any_float();
  r.kappa = rng.any_float();
  r.ffi = rng.any_float();
  r.spike = rng.below(2);
  r.collision = rng.below(2);
  r.ffi_active = rng.below(2);
  r.escape = static_cast<EscapeCommand>(rng.below(5));
  r.status = static_cast<uint16_t>(rng.next());
  r.processing_time_us = rng.next();
  return r;
}

TEST(Soak, DetectorLinkDecoderRecoversEveryFrameFromGarbage) {
  Rng rng(20261214);
  std::vector<uint8_t> stream;
  std::vector<std::vector<uint8_t>> sent;
  uint8_t buf[kDetectorLinkMaxFrameBytes];
  for (uint32_t i = 0; i < 5000; ++i) {
    size_t n;
    if (rng.below(8) == 0) {
      Heartbeat h;
      h.uptime_us = rng.next();
      h.status = static_cast<uint16_t>(rng.next());
      h.frames_captured = rng.next();
      n = encode_heartbeat(h, buf, sizeof buf);
    } else {
      n = encode_lgmd_result(random_result(rng, i), buf, sizeof buf);
    }
    ASSERT_GT(n, 0u);
    std::vector<uint8_t> frame(buf, buf + n);
    add_garbage(rng, stream, kDetectorLinkSync0, kDetectorLinkSync1, frame);
    stream.insert(stream.end(), frame.begin(), frame.end());
    sent.push_back(frame);
  }

  DetectorLinkDecoder d;
  std::vector<std::vector<uint8_t>> received;
  auto take = [&](DetectorLinkDecoder::Event e) {
    if (e == DetectorLinkDecoder::Event::none) return false;
    const size_t n = e == DetectorLinkDecoder::Event::lgmd_result ? encode_lgmd_result(d.lgmd_result(), buf, sizeof buf)
                                                                  : encode_heartbeat(d.heartbeat(), buf, sizeof buf);
    received.emplace_back(buf, buf + n);
    return true;
  };
  for (uint8_t b : stream)
    if (take(d.push(b)))
      while (take(d.poll())) {
      }
  ASSERT_EQ(received.size(), sent.size());
  for (size_t i = 0; i < sent.size(); ++i) ASSERT_EQ(received[i], sent[i]) << "frame " << i;
  const auto s = d.stats();
  EXPECT_GT(s.framing.bad_crc + s.framing.bad_length + s.framing.unknown_id + s.framing.bad_version, 0u);
  EXPECT_GT(s.framing.garbage_bytes, 0u);
  EXPECT_EQ(s.framing.frames_ok, sent.size());
}

TEST(Soak, TelemetryDecoderRecoversEveryFrameFromGarbage) {
  Rng rng(7);
  std::vector<uint8_t> stream;
  std::vector<std::vector<uint8_t>> sent;
  uint8_t buf[kNrf24MaxPayloadBytes];
  for (uint32_t i = 0; i < 5000; ++i) {
    size_t n = 0;
    switch (rng.below(3)) {
      case 0: {
        AttitudeTelemetry m;
        m.time_ms = i;
        m.roll_cdeg = static_cast<int16_t>(rng.next());
        m.yaw_rate_cdegps = static_cast<int16_t>(rng.next());
        n = encode_telemetry(m, buf, sizeof buf);
        break;
      }
      case 1: {
        LgmdTelemetry m;
        m.time_ms = i;
        m.last_command = static_cast<EscapeCommand>(rng.below(5));
        m.lgmd_flags = static_cast<uint8_t>(rng.below(8));
        m.u_potential = rng.any_float();
        n = encode_telemetry(m, buf, sizeof buf);
        break;
      }
      default: {
        FaultTelemetry m;
        m.time_ms = i;
        m.link_crc_errors = static_cast<uint16_t>(rng.next());
        n = encode_telemetry(m, buf, sizeof buf);
        break;
      }
    }
    ASSERT_GT(n, 0u);
    std::vector<uint8_t> frame(buf, buf + n);
    add_garbage(rng, stream, kTelemetrySync0, kTelemetrySync1, frame);
    stream.insert(stream.end(), frame.begin(), frame.end());
    sent.push_back(frame);
  }
  TelemetryDecoder d;
  std::vector<uint32_t> times;
  for (uint8_t b : stream) {
    if (d.push(b)) {
      times.push_back(d.message().attitude.time_ms * (d.message().id == TelemetryId::attitude) +
                      d.message().lgmd.time_ms * (d.message().id == TelemetryId::lgmd) +
                      d.message().faults.time_ms * (d.message().id == TelemetryId::faults));
      while (d.poll()) times.push_back(UINT32_MAX);  // never expected here
    }
  }
  ASSERT_EQ(times.size(), sent.size());
  for (uint32_t i = 0; i < times.size(); ++i) ASSERT_EQ(times[i], i);
  EXPECT_EQ(d.stats().messages, sent.size());
}

TEST(Soak, SensorBusAssemblersRecoverEveryTransactionFromStrayFrames) {
  Rng rng(99);
  SensorRequestAssembler server(sensor_node::flight_controller);
  SensorResponseAssembler fc(sensor_node::flight_controller);
  uint32_t requests_ok = 0, responses_ok = 0;
  CanFrame frames[kSensorMaxFrames];

  auto stray = [&](uint8_t next_txn) {
    const uint32_t n = rng.below(4);
    for (uint32_t k = 0; k < n; ++k) {
      CanFrame f;
      if (rng.below(2)) {  // anything at all
        f.extended = rng.below(2);
        f.id = rng.next() & (f.extended ? kCanExtIdMask : kCanStdIdMask);
        f.remote = rng.below(8) == 0;
      } else {  // a plausible sensor-bus frame of this node
        f.extended = true;
        f.id = sensor_can_id(rng.below(2) ? SensorFrameKind::request : SensorFrameKind::response,
                             sensor_node::flight_controller, static_cast<uint8_t>(next_txn + rng.below(3) - 1),
                             static_cast<uint8_t>(rng.below(4)));
      }
      f.dlc = static_cast<uint8_t>(rng.below(9));
      for (auto& b : f.data) b = rng.byte();
      server.push(f);
      fc.push(f);
    }
  };

  for (uint32_t i = 0; i < 4000; ++i) {
    SensorRequest req;
    req.node = sensor_node::flight_controller;
    req.txn = static_cast<uint8_t>(i);
    if (rng.below(2)) {
      req.op = SensorOp::spi_transfer;
      req.bus = SensorBusId::spi1;
      req.tx_len = req.rx_len = static_cast<uint8_t>(1 + rng.below(kSensorMaxDataBytes));
    } else {
      req.op = SensorOp::i2c_transfer;
      req.bus = SensorBusId::i2c1;
      req.address = static_cast<uint8_t>(rng.below(128));
      req.tx_len = static_cast<uint8_t>(rng.below(kSensorMaxDataBytes + 1));
      req.rx_len = static_cast<uint8_t>(rng.below(kSensorMaxDataBytes + 1));
    }
    for (auto& b : req.tx) b = rng.byte();
    stray(req.txn);
    const size_t n = encode_sensor_request(req, frames, kSensorMaxFrames);
    ASSERT_GT(n, 0u);
    bool complete = false;
    for (size_t k = 0; k < n; ++k) complete = server.push(frames[k]);
    ASSERT_TRUE(complete) << "request " << i;
    const SensorRequest& got = server.request();
    ASSERT_EQ(got.txn, req.txn);
    ASSERT_EQ(got.tx_len, req.tx_len);
    for (int k = 0; k < req.tx_len; ++k) ASSERT_EQ(got.tx[k], req.tx[k]);
    ++requests_ok;

    fc.expect(req);
    stray(req.txn);
    SensorResponse resp;
    resp.node = req.node;
    resp.txn = req.txn;
    resp.op = req.op;
    resp.bus = req.bus;
    resp.address = req.address;
    resp.rx_len = req.rx_len;
    for (auto& b : resp.rx) b = rng.byte();
    const size_t m = encode_sensor_response(resp, frames, kSensorMaxFrames);
    ASSERT_GT(m, 0u);
    complete = false;
    for (size_t k = 0; k < m; ++k) complete = fc.push(frames[k]);
    ASSERT_TRUE(complete) << "response " << i;
    for (int k = 0; k < resp.rx_len; ++k) ASSERT_EQ(fc.response().rx[k], resp.rx[k]);
    ++responses_ok;
  }
  EXPECT_EQ(server.stats().completed, requests_ok);
  EXPECT_EQ(fc.stats().completed, responses_ok);
  EXPECT_GT(server.stats().foreign + server.stats().out_of_order + server.stats().bad_header, 0u);
}

TEST(Soak, PureRandomBytesNeverProduceFramesAndEveryByteIsAccounted) {
  // 1 MiB of noise: the framing layer may not deliver anything a CRC-16 would
  // not let through by chance (expected about 0 here), and it must account for
  // every byte as garbage or pending.
  Rng rng(4242);
  std::vector<uint8_t> noise(1u << 20);
  for (auto& b : noise) b = rng.byte();
  for (const FramingSpec* spec : {&detector_link_framing(), &telemetry_framing()}) {
    FrameDecoder d(*spec);
    uint64_t in_frames = 0;
    for (uint8_t b : noise)
      for (bool got = d.push(b); got; got = d.poll()) in_frames += frame_bytes(d.frame().length);
    EXPECT_EQ(in_frames + d.stats().garbage_bytes + d.pending_bytes(), noise.size());
    EXPECT_LE(d.stats().frames_ok, 1u);
  }
  // CAN records and candump lines cut from the same noise: decoders answer
  // with a named error or a frame that re-encodes identically.
  for (size_t at = 0; at + kCanRecordBytes <= 4096 * kCanRecordBytes; at += kCanRecordBytes) {
    CanFrame f;
    if (decode_can_record(noise.data() + at, kCanRecordBytes, f) == CanRecordError::ok) {
      uint8_t out[kCanRecordBytes];
      ASSERT_EQ(encode_can_record(f, out, sizeof out), kCanRecordBytes);
      for (size_t i = 0; i < 8u + f.dlc; ++i) ASSERT_EQ(out[i], noise[at + i]);
    }
  }
  uint32_t parsed = 0;
  for (size_t at = 0; at + 64 <= 65536; at += 64) {
    CandumpRecord r;
    const auto p = parse_candump_line(reinterpret_cast<const char*>(noise.data() + at), 64, r);
    ASSERT_LE(p.offset, 64u);
    parsed += p.error == CandumpError::ok;
  }
  EXPECT_EQ(parsed, 0u);
}

}  // namespace
