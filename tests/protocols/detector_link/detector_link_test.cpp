#include "protocols/detector_link.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "golden_vectors.hpp"
#include "protocols/crc16.hpp"

namespace {

using namespace protocols;

LgmdResult basic_result() {
  LgmdResult r;
  r.seq = 42;
  r.capture_time_us = 1234567890123ull;
  r.u_potential = 12.25f;
  r.d_potential = 3.5f;
  r.l_potential = 0.0f;
  r.r_potential = 200.75f;
  r.kappa = 216.5f;
  r.ffi = 2.375f;
  r.spike = true;
  r.collision = true;
  r.ffi_active = false;
  r.escape = EscapeCommand::left;
  r.status = detector_status::camera_stalled;
  r.processing_time_us = 8123;
  return r;
}

LgmdResult extreme_result() {
  LgmdResult r;
  r.seq = 0xFFFFFFFFu;
  r.capture_time_us = std::numeric_limits<uint64_t>::max();
  r.u_potential = std::bit_cast<float>(0x7FC00001u);
  r.d_potential = std::numeric_limits<float>::infinity();
  r.l_potential = -0.0f;
  r.r_potential = std::bit_cast<float>(0x00000001u);
  r.kappa = 255.0f;
  r.ffi = 0.1f;
  r.spike = r.collision = r.ffi_active = true;
  r.escape = EscapeCommand::right;
  r.status = 0x001F;
  r.processing_time_us = 0;
  return r;
}

Heartbeat basic_heartbeat() {
  Heartbeat h;
  h.uptime_us = 3600000000ull;
  h.status = detector_status::camera_not_configured;
  h.frames_captured = 108000;
  h.frames_processed = 107990;
  h.frames_dropped = 10;
  h.link_tx_dropped = 3;
  return h;
}

// Bit-for-bit: NaN payloads and signed zeros included.
void expect_same_bits(const LgmdResult& a, const LgmdResult& b) {
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.capture_time_us, b.capture_time_us);
  EXPECT_EQ(std::bit_cast<uint32_t>(a.u_potential), std::bit_cast<uint32_t>(b.u_potential));
  EXPECT_EQ(std::bit_cast<uint32_t>(a.d_potential), std::bit_cast<uint32_t>(b.d_potential));
  EXPECT_EQ(std::bit_cast<uint32_t>(a.l_potential), std::bit_cast<uint32_t>(b.l_potential));
  EXPECT_EQ(std::bit_cast<uint32_t>(a.r_potential), std::bit_cast<uint32_t>(b.r_potential));
  EXPECT_EQ(std::bit_cast<uint32_t>(a.kappa), std::bit_cast<uint32_t>(b.kappa));
  EXPECT_EQ(std::bit_cast<uint32_t>(a.ffi), std::bit_cast<uint32_t>(b.ffi));
  EXPECT_EQ(a.spike, b.spike);
  EXPECT_EQ(a.collision, b.collision);
  EXPECT_EQ(a.ffi_active, b.ffi_active);
  EXPECT_EQ(a.escape, b.escape);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.processing_time_us, b.processing_time_us);
}

void expect_same(const Heartbeat& a, const Heartbeat& b) {
  EXPECT_EQ(a.uptime_us, b.uptime_us);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.frames_captured, b.frames_captured);
  EXPECT_EQ(a.frames_processed, b.frames_processed);
  EXPECT_EQ(a.frames_dropped, b.frames_dropped);
  EXPECT_EQ(a.link_tx_dropped, b.link_tx_dropped);
}

std::vector<uint8_t> encode(const LgmdResult& r) {
  std::vector<uint8_t> out(kDetectorLinkMaxFrameBytes);
  out.resize(encode_lgmd_result(r, out.data(), out.size()));
  return out;
}

std::vector<uint8_t> encode(const Heartbeat& h) {
  std::vector<uint8_t> out(kDetectorLinkMaxFrameBytes);
  out.resize(encode_heartbeat(h, out.data(), out.size()));
  return out;
}

TEST(DetectorLink, EncodersMatchGoldenVectors) {
  const auto golden = golden::load_hex("detector_link.hex");
  EXPECT_EQ(encode(basic_result()), golden::get(golden, "lgmd_result_basic"));
  EXPECT_EQ(encode(extreme_result()), golden::get(golden, "lgmd_result_extremes"));
  EXPECT_EQ(encode(basic_heartbeat()), golden::get(golden, "heartbeat_basic"));
}

TEST(DetectorLink, DecoderReadsGoldenVectorsBitExact) {
  const auto golden = golden::load_hex("detector_link.hex");
  DetectorLinkDecoder d;
  std::vector<DetectorLinkDecoder::Event> events;
  for (const char* name : {"lgmd_result_basic", "heartbeat_basic", "lgmd_result_extremes"}) {
    for (uint8_t b : golden::get(golden, name)) {
      const auto e = d.push(b);
      if (e == DetectorLinkDecoder::Event::none) continue;
      events.push_back(e);
      if (events.size() == 1) expect_same_bits(d.lgmd_result(), basic_result());
      if (events.size() == 2) expect_same(d.heartbeat(), basic_heartbeat());
      if (events.size() == 3) expect_same_bits(d.lgmd_result(), extreme_result());
    }
  }
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0], DetectorLinkDecoder::Event::lgmd_result);
  EXPECT_EQ(events[1], DetectorLinkDecoder::Event::heartbeat);
  EXPECT_EQ(events[2], DetectorLinkDecoder::Event::lgmd_result);
  EXPECT_TRUE(std::isnan(d.lgmd_result().u_potential));
  EXPECT_TRUE(std::signbit(d.lgmd_result().l_potential));
  const auto s = d.stats();
  EXPECT_EQ(s.lgmd_results, 2u);
  EXPECT_EQ(s.heartbeats, 1u);
  EXPECT_EQ(s.framing.frames_ok, 3u);
}

TEST(DetectorLink, RoundTripOfEveryEscapeCommandAndFlag) {
  for (uint8_t cmd = 0; cmd <= 4; ++cmd) {
    for (uint8_t flags = 0; flags < 8; ++flags) {
      LgmdResult r = basic_result();
      r.escape = static_cast<EscapeCommand>(cmd);
      r.spike = flags & 1;
      r.collision = flags & 2;
      r.ffi_active = flags & 4;
      r.seq = cmd * 8u + flags;
      const auto bytes = encode(r);
      ASSERT_EQ(bytes.size(), kLgmdResultFrameBytes);
      DetectorLinkDecoder d;
      DetectorLinkDecoder::Event last = DetectorLinkDecoder::Event::none;
      for (uint8_t b : bytes) last = d.push(b);
      ASSERT_EQ(last, DetectorLinkDecoder::Event::lgmd_result);
      expect_same_bits(d.lgmd_result(), r);
    }
  }
}

TEST(DetectorLink, WireValuesOfTheEscapeCommand) {
  EXPECT_EQ(static_cast<uint8_t>(EscapeCommand::none), 0);
  EXPECT_EQ(static_cast<uint8_t>(EscapeCommand::up), 1);
  EXPECT_EQ(static_cast<uint8_t>(EscapeCommand::down), 2);
  EXPECT_EQ(static_cast<uint8_t>(EscapeCommand::left), 3);
  EXPECT_EQ(static_cast<uint8_t>(EscapeCommand::right), 4);
  const auto bytes = encode(basic_result());
  EXPECT_EQ(bytes[kFrameHeaderBytes + 37], 3);  // left
}

TEST(DetectorLink, EncodersRefuseShortBuffersAndInvalidCommands) {
  uint8_t out[64];
  EXPECT_EQ(encode_lgmd_result(basic_result(), out, kLgmdResultFrameBytes - 1), 0u);
  EXPECT_EQ(encode_lgmd_result(basic_result(), out, kLgmdResultFrameBytes), kLgmdResultFrameBytes);
  EXPECT_EQ(encode_heartbeat(basic_heartbeat(), out, kHeartbeatFrameBytes - 1), 0u);
  EXPECT_EQ(encode_heartbeat(basic_heartbeat(), out, kHeartbeatFrameBytes), kHeartbeatFrameBytes);
  LgmdResult bad = basic_result();
  bad.escape = static_cast<EscapeCommand>(5);
  EXPECT_EQ(encode_lgmd_result(bad, out, sizeof out), 0u);
}

// A frame with a good CRC but an out-of-range field: re-CRC after editing.
std::vector<uint8_t> with_payload_byte(std::vector<uint8_t> frame, size_t offset, uint8_t value) {
  frame[kFrameHeaderBytes + offset] = value;
  const uint16_t crc = crc16(frame.data() + 2, frame.size() - 4);
  frame[frame.size() - 2] = static_cast<uint8_t>(crc);
  frame[frame.size() - 1] = static_cast<uint8_t>(crc >> 8);
  return frame;
}

TEST(DetectorLink, OutOfRangeFieldsAreCountedNotDelivered) {
  const auto good = encode(basic_result());
  DetectorLinkDecoder d;
  for (uint8_t b : with_payload_byte(good, 37, 5)) EXPECT_EQ(d.push(b), DetectorLinkDecoder::Event::none);
  for (uint8_t b : with_payload_byte(good, 36, 0x08)) EXPECT_EQ(d.push(b), DetectorLinkDecoder::Event::none);
  EXPECT_EQ(d.stats().bad_field, 2u);
  EXPECT_EQ(d.stats().lgmd_results, 0u);
  DetectorLinkDecoder::Event last = DetectorLinkDecoder::Event::none;
  for (uint8_t b : good) last = d.push(b);
  EXPECT_EQ(last, DetectorLinkDecoder::Event::lgmd_result);
}

TEST(DetectorLink, ErrorPathsAreCountedByKind) {
  const auto good = encode(basic_result());
  std::vector<uint8_t> stream = {0x00, 0x11, 0x22};  // garbage before
  auto bad_crc = good;
  bad_crc[20] ^= 0x04;
  stream.insert(stream.end(), bad_crc.begin(), bad_crc.end());
  auto bad_version = good;
  bad_version[4] = 2;
  stream.insert(stream.end(), bad_version.begin(), bad_version.end());
  auto unknown = good;
  unknown[3] = 0x7F;
  stream.insert(stream.end(), unknown.begin(), unknown.end());
  auto bad_length = good;
  bad_length[2] = 26;  // the heartbeat's length on a result id
  stream.insert(stream.end(), bad_length.begin(), bad_length.end());
  stream.insert(stream.end(), good.begin(), good.end());
  DetectorLinkDecoder d;
  int results = 0;
  for (uint8_t b : stream) results += d.push(b) == DetectorLinkDecoder::Event::lgmd_result;
  const auto s = d.stats();
  EXPECT_EQ(results, 1);
  EXPECT_EQ(s.framing.bad_crc, 1u);
  EXPECT_EQ(s.framing.bad_version, 1u);
  EXPECT_EQ(s.framing.unknown_id, 1u);
  EXPECT_EQ(s.framing.bad_length, 1u);
  EXPECT_EQ(s.framing.garbage_bytes, 3u + 4u * kLgmdResultFrameBytes);
}

TEST(DetectorLink, LinkBudgetAt115200Baud8N1) {
  // 10 bits per byte on the line; 30 results and 1 heartbeat per second.
  const double bytes_per_s = 30.0 * kLgmdResultFrameBytes + 1.0 * kHeartbeatFrameBytes;
  const double capacity = 115200.0 / 10.0;
  EXPECT_NEAR(bytes_per_s, 1563.0, 1e-9);
  EXPECT_NEAR(bytes_per_s / capacity, 0.1357, 0.0005);
  // One result occupies the line for 4.43 ms, far inside the 33.3 ms frame period.
  EXPECT_NEAR(kLgmdResultFrameBytes / capacity * 1000.0, 4.427, 0.001);
  EXPECT_LT(bytes_per_s / capacity, 0.25);
}

// --- parameter set and acknowledgement -----------------------------------

LgmdParamSet basic_param_set() {
  LgmdParamSet s;
  s.seq = 7;
  s.layout = 1;
  s.normalisation = 0;
  s.selectivity = 2;
  s.escape_policy = 0;
  s.n_sp = 4;
  s.rise_window = 4;
  const float v[] = {0.3f, 4.0f, 0.01f, 0.5f, 15.0f, 10.0f, 0.5f, 4.0f, 30.0f, 1.2f, 0.3f, 0.1f, 1.2f, 0.5f, 30.0f};
  for (size_t i = 0; i < kLgmdParamFloatCount; ++i) s.floats[i] = v[i];
  return s;
}

LgmdParamAck accepted_ack() {
  LgmdParamAck a;
  a.seq = 7;
  a.result = ParamAckResult::accepted;
  a.field = param_field::none;
  a.params_crc = lgmd_param_set_crc(basic_param_set());
  a.applied_seq = 7;
  return a;
}

std::vector<uint8_t> encode(const LgmdParamSet& s) {
  std::vector<uint8_t> out(kDetectorLinkMaxFrameBytes);
  out.resize(encode_lgmd_param_set(s, out.data(), out.size()));
  return out;
}

std::vector<uint8_t> encode(const LgmdParamAck& a) {
  std::vector<uint8_t> out(kDetectorLinkMaxFrameBytes);
  out.resize(encode_lgmd_param_ack(a, out.data(), out.size()));
  return out;
}

void expect_same_bits(const LgmdParamSet& a, const LgmdParamSet& b) {
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.layout, b.layout);
  EXPECT_EQ(a.normalisation, b.normalisation);
  EXPECT_EQ(a.selectivity, b.selectivity);
  EXPECT_EQ(a.escape_policy, b.escape_policy);
  EXPECT_EQ(a.n_sp, b.n_sp);
  EXPECT_EQ(a.rise_window, b.rise_window);
  for (size_t i = 0; i < kLgmdParamFloatCount; ++i)
    EXPECT_EQ(std::bit_cast<uint32_t>(a.floats[i]), std::bit_cast<uint32_t>(b.floats[i])) << kLgmdParamFloatNames[i];
}

TEST(DetectorLinkParams, EncodersMatchGoldenVectors) {
  const auto golden = golden::load_hex("detector_link.hex");
  EXPECT_EQ(encode(basic_param_set()), golden::get(golden, "lgmd_param_set_basic"));
  EXPECT_EQ(encode(accepted_ack()), golden::get(golden, "lgmd_param_ack_accepted"));
  LgmdParamAck rejected = accepted_ack();
  rejected.seq = 8;
  rejected.result = ParamAckResult::out_of_range;
  rejected.field = param_field::first_float + 7;  // c2
  EXPECT_EQ(encode(rejected), golden::get(golden, "lgmd_param_ack_rejected"));
}

TEST(DetectorLinkParams, DecoderReadsGoldenVectorsBitExact) {
  const auto golden = golden::load_hex("detector_link.hex");
  DetectorLinkDecoder d;
  std::vector<DetectorLinkDecoder::Event> events;
  for (const char* name : {"lgmd_param_set_basic", "lgmd_param_ack_rejected"})
    for (uint8_t b : golden::get(golden, name))
      if (const auto e = d.push(b); e != DetectorLinkDecoder::Event::none) events.push_back(e);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0], DetectorLinkDecoder::Event::lgmd_param_set);
  EXPECT_EQ(events[1], DetectorLinkDecoder::Event::lgmd_param_ack);
  expect_same_bits(d.param_set(), basic_param_set());
  EXPECT_EQ(d.param_ack().seq, 8u);
  EXPECT_EQ(d.param_ack().result, ParamAckResult::out_of_range);
  EXPECT_EQ(d.param_ack().field, 13);
  EXPECT_EQ(d.param_ack().params_crc, lgmd_param_set_crc(basic_param_set()));
  EXPECT_EQ(d.param_ack().applied_seq, 7u);
  EXPECT_EQ(d.stats().param_sets, 1u);
  EXPECT_EQ(d.stats().param_acks, 1u);
}

TEST(DetectorLinkParams, FloatsTravelBitForBitAndTheCrcSeesEveryBit) {
  LgmdParamSet s = basic_param_set();
  s.floats[0] = std::bit_cast<float>(0x7FC00001u);  // NaN payload: the detector refuses it, the wire keeps it
  s.floats[1] = -0.0f;
  s.floats[2] = std::bit_cast<float>(0x00000001u);
  s.floats[14] = std::numeric_limits<float>::infinity();
  s.seq = 0xFFFFFFFFu;
  s.layout = 0xEE;
  s.selectivity = 0xFF;
  DetectorLinkDecoder d;
  DetectorLinkDecoder::Event last = DetectorLinkDecoder::Event::none;
  for (uint8_t b : encode(s)) last = d.push(b);
  ASSERT_EQ(last, DetectorLinkDecoder::Event::lgmd_param_set);
  expect_same_bits(d.param_set(), s);
  // The CRC leaves seq out and covers every parameter bit.
  LgmdParamSet other_seq = basic_param_set();
  other_seq.seq = 99;
  EXPECT_EQ(lgmd_param_set_crc(other_seq), lgmd_param_set_crc(basic_param_set()));
  for (size_t i = 0; i < kLgmdParamFloatCount; ++i) {
    LgmdParamSet t = basic_param_set();
    t.floats[i] = std::bit_cast<float>(std::bit_cast<uint32_t>(t.floats[i]) ^ 1u);
    EXPECT_NE(lgmd_param_set_crc(t), lgmd_param_set_crc(basic_param_set())) << kLgmdParamFloatNames[i];
  }
}

TEST(DetectorLinkParams, CorruptedFramesAreCountedNotDelivered) {
  const auto good = encode(basic_param_set());
  ASSERT_EQ(good.size(), kLgmdParamSetFrameBytes);
  std::vector<uint8_t> stream;
  for (size_t bit = 0; bit < 8 * (good.size() - 2); bit += 37) {  // single bit flips after the sync bytes
    auto bad = good;
    bad[2 + bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    stream.insert(stream.end(), bad.begin(), bad.end());
  }
  auto cut = good;
  cut.resize(40);  // a set cut short, then a whole one
  stream.insert(stream.end(), cut.begin(), cut.end());
  stream.insert(stream.end(), good.begin(), good.end());
  DetectorLinkDecoder d;
  int sets = 0;
  for (uint8_t b : stream)
    for (auto e = d.push(b); e != DetectorLinkDecoder::Event::none; e = d.poll())
      sets += e == DetectorLinkDecoder::Event::lgmd_param_set;
  EXPECT_EQ(sets, 1);
  expect_same_bits(d.param_set(), basic_param_set());
  const auto s = d.stats();
  EXPECT_EQ(s.param_sets, 1u);
  EXPECT_GT(s.framing.bad_crc + s.framing.bad_length + s.framing.unknown_id + s.framing.bad_version, 0u);
  EXPECT_EQ(s.framing.truncated, 1u);
}

TEST(DetectorLinkParams, AnAckWithAnUndefinedResultIsABadField) {
  const auto good = encode(accepted_ack());
  DetectorLinkDecoder d;
  for (uint8_t b : with_payload_byte(good, 4, 4)) EXPECT_EQ(d.push(b), DetectorLinkDecoder::Event::none);
  EXPECT_EQ(d.stats().bad_field, 1u);
  EXPECT_EQ(d.stats().param_acks, 0u);
  LgmdParamAck bad = accepted_ack();
  bad.result = static_cast<ParamAckResult>(9);
  uint8_t out[kDetectorLinkMaxFrameBytes];
  EXPECT_EQ(encode_lgmd_param_ack(bad, out, sizeof out), 0u);
  EXPECT_EQ(encode_lgmd_param_set(basic_param_set(), out, kLgmdParamSetFrameBytes - 1), 0u);
  EXPECT_EQ(encode_lgmd_param_ack(accepted_ack(), out, kLgmdParamAckFrameBytes - 1), 0u);
}

TEST(DetectorLinkParams, AGoodFrameBehindABadOneInTheSameRescanIsTakenAtOnce) {
  // A cut-short parameter set's header claims 77 bytes and swallows an ack
  // with a bad field and a good ack. At the 77th byte its CRC fails and the
  // rescan completes both acks on that one byte: the good one must come out
  // of that push, not wait for a byte that may never come.
  const auto bad = with_payload_byte(encode(accepted_ack()), 4, 4);
  const auto good = encode(accepted_ack());
  const FramingSpec& spec = detector_link_framing();
  std::vector<uint8_t> stream = {spec.sync0, spec.sync1, static_cast<uint8_t>(kLgmdParamSetPayloadBytes),
                                 static_cast<uint8_t>(DetectorMessageId::lgmd_param_set), spec.version};
  stream.insert(stream.end(), bad.begin(), bad.end());
  stream.insert(stream.end(), good.begin(), good.end());
  stream.resize(kLgmdParamSetFrameBytes, 0x00);  // the rest of the claimed frame
  DetectorLinkDecoder d;
  std::vector<std::pair<size_t, DetectorLinkDecoder::Event>> events;
  for (size_t i = 0; i < stream.size(); ++i)
    for (auto e = d.push(stream[i]); e != DetectorLinkDecoder::Event::none; e = d.poll()) events.emplace_back(i, e);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].first, stream.size() - 1);
  EXPECT_EQ(events[0].second, DetectorLinkDecoder::Event::lgmd_param_ack);
  EXPECT_EQ(d.stats().bad_field, 1u);
  EXPECT_EQ(d.stats().param_acks, 1u);
}

TEST(DetectorLinkParams, LinkBudgetWithParameterTraffic) {
  const double capacity = 115200.0 / 10.0;
  // A set occupies the FC -> detector line for 6.68 ms; an ack the other way 1.65 ms.
  EXPECT_NEAR(kLgmdParamSetFrameBytes / capacity * 1000.0, 6.684, 0.001);
  EXPECT_NEAR(kLgmdParamAckFrameBytes / capacity * 1000.0, 1.649, 0.001);
  const double with_acks = 30.0 * kLgmdResultFrameBytes + kHeartbeatFrameBytes + kLgmdParamAckFrameBytes;
  EXPECT_NEAR(with_acks, 1582.0, 1e-9);
  EXPECT_LT(with_acks / capacity, 0.25);
}

}  // namespace
