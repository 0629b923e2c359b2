#include "protocols/telemetry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "golden_vectors.hpp"
#include "protocols/crc16.hpp"

namespace {

using namespace protocols;

AttitudeTelemetry attitude() {
  AttitudeTelemetry m;
  m.time_ms = 123456;
  m.roll_cdeg = -1250;
  m.pitch_cdeg = 300;
  m.yaw_cdeg = 17999;
  m.roll_rate_cdegps = -32768;
  m.pitch_rate_cdegps = 0;
  m.yaw_rate_cdegps = 32767;
  return m;
}
PositionTelemetry position() {
  PositionTelemetry m;
  m.time_ms = 123456;
  m.x_mm = -1500;
  m.y_mm = 2500000;
  m.z_mm = 1200;
  m.vx_mmps = -500;
  m.vy_mmps = 0;
  m.vz_mmps = 250;
  return m;
}
MotorTelemetry motors() {
  MotorTelemetry m;
  m.time_ms = 123460;
  m.motor_us[0] = 1100;
  m.motor_us[1] = 1200;
  m.motor_us[2] = 1300;
  m.motor_us[3] = 1400;
  m.throttle_permille = 512;
  return m;
}
StatusTelemetry status() {
  StatusTelemetry m;
  m.time_ms = 123470;
  m.mode = FlightMode::escape;
  m.armed = true;
  m.failsafe_flags = 0x0003;
  m.battery_mv = 11100;
  m.loop_time_us = 2500;
  return m;
}
LgmdTelemetry lgmd() {
  LgmdTelemetry m;
  m.time_ms = 123480;
  m.last_command = EscapeCommand::down;
  m.lgmd_flags = lgmd_flags::spike | lgmd_flags::collision;
  m.detector_status = 0;
  m.u_potential = 10.5f;
  m.d_potential = 0.25f;
  m.l_potential = 100.0f;
  m.r_potential = 3.0f;
  return m;
}
FaultTelemetry faults() {
  FaultTelemetry m;
  m.time_ms = 123490;
  m.link_crc_errors = 1;
  m.link_framing_errors = 2;
  m.link_timeouts = 3;
  m.imu_errors = 4;
  m.flow_errors = 5;
  m.ranger_errors = 6;
  m.radio_tx_failures = 7;
  m.bus_timeouts = 8;
  m.control_overruns = 9;
  m.escape_commands = 65535;
  return m;
}

EscapeDecisionTelemetry escape_decision() {
  EscapeDecisionTelemetry m;
  m.time_ms = 123500;
  m.decision_index = 65534;
  m.command = EscapeCommand::up;
  m.decision = EscapeDecision::ignored_refractory;
  m.first_seq = 0xFFFFFFFFu;  // the entry spans the detector's seq wrap
  m.last_seq = 17;
  m.capture_time_us = 0xDEADBEEFu;
  m.results = 65535;
  m.decided_age_ms = 300;
  return m;
}

template <class M>
std::vector<uint8_t> encode(const M& m) {
  std::vector<uint8_t> out(kNrf24MaxPayloadBytes);
  out.resize(encode_telemetry(m, out.data(), out.size()));
  return out;
}

TEST(Telemetry, EncodersMatchGoldenVectorsAndFitTheRadio) {
  const auto golden = golden::load_hex("telemetry.hex");
  const std::vector<std::pair<const char*, std::vector<uint8_t>>> encoded = {
      {"attitude", encode(attitude())}, {"position", encode(position())}, {"motors", encode(motors())},
      {"status", encode(status())},     {"lgmd", encode(lgmd())},         {"faults", encode(faults())},
      {"escape_decision", encode(escape_decision())}};
  for (const auto& [name, bytes] : encoded) {
    EXPECT_EQ(bytes, golden::get(golden, name)) << name;
    EXPECT_LE(bytes.size(), kNrf24MaxPayloadBytes) << name;
    EXPECT_GT(bytes.size(), kFrameOverheadBytes) << name;
  }
}

TEST(Telemetry, PacketDecoderRoundTripsEveryMessage) {
  const auto golden = golden::load_hex("telemetry.hex");
  TelemetryMessage m;
  auto packet = golden::get(golden, "attitude");
  packet.resize(kNrf24MaxPayloadBytes, 0);  // the radio pads to its payload width
  ASSERT_EQ(decode_telemetry_packet(packet.data(), packet.size(), m), FrameError::ok);
  EXPECT_EQ(m.id, TelemetryId::attitude);
  EXPECT_EQ(m.attitude.roll_cdeg, -1250);
  EXPECT_EQ(m.attitude.yaw_cdeg, 17999);
  EXPECT_EQ(m.attitude.roll_rate_cdegps, -32768);
  EXPECT_EQ(m.attitude.yaw_rate_cdegps, 32767);

  packet = golden::get(golden, "position");
  ASSERT_EQ(decode_telemetry_packet(packet.data(), packet.size(), m), FrameError::ok);
  EXPECT_EQ(m.id, TelemetryId::position);
  EXPECT_EQ(m.position.x_mm, -1500);
  EXPECT_EQ(m.position.y_mm, 2500000);
  EXPECT_EQ(m.position.vx_mmps, -500);
  EXPECT_EQ(m.position.vz_mmps, 250);

  packet = golden::get(golden, "motors");
  ASSERT_EQ(decode_telemetry_packet(packet.data(), packet.size(), m), FrameError::ok);
  EXPECT_EQ(m.motors.motor_us[3], 1400);
  EXPECT_EQ(m.motors.throttle_permille, 512);

  packet = golden::get(golden, "status");
  ASSERT_EQ(decode_telemetry_packet(packet.data(), packet.size(), m), FrameError::ok);
  EXPECT_EQ(m.status.mode, FlightMode::escape);
  EXPECT_TRUE(m.status.armed);
  EXPECT_EQ(m.status.battery_mv, 11100);

  packet = golden::get(golden, "lgmd");
  ASSERT_EQ(decode_telemetry_packet(packet.data(), packet.size(), m), FrameError::ok);
  EXPECT_EQ(m.lgmd.last_command, EscapeCommand::down);
  EXPECT_EQ(m.lgmd.lgmd_flags, 3);
  EXPECT_EQ(m.lgmd.l_potential, 100.0f);  // bit-exact floats
  EXPECT_EQ(m.lgmd.d_potential, 0.25f);

  packet = golden::get(golden, "faults");
  ASSERT_EQ(decode_telemetry_packet(packet.data(), packet.size(), m), FrameError::ok);
  EXPECT_EQ(m.faults.link_crc_errors, 1);
  EXPECT_EQ(m.faults.control_overruns, 9);
  EXPECT_EQ(m.faults.escape_commands, 65535);

  packet = golden::get(golden, "escape_decision");
  packet.resize(kNrf24MaxPayloadBytes, 0);
  ASSERT_EQ(decode_telemetry_packet(packet.data(), packet.size(), m), FrameError::ok);
  EXPECT_EQ(m.id, TelemetryId::escape_decision);
  EXPECT_EQ(m.escape_decision.time_ms, 123500u);
  EXPECT_EQ(m.escape_decision.decision_index, 65534);
  EXPECT_EQ(m.escape_decision.command, EscapeCommand::up);
  EXPECT_EQ(m.escape_decision.decision, EscapeDecision::ignored_refractory);
  EXPECT_EQ(m.escape_decision.first_seq, 0xFFFFFFFFu);
  EXPECT_EQ(m.escape_decision.last_seq, 17u);
  EXPECT_EQ(m.escape_decision.capture_time_us, 0xDEADBEEFu);
  EXPECT_EQ(m.escape_decision.results, 65535);
  EXPECT_EQ(m.escape_decision.decided_age_ms, 300);
}

std::vector<uint8_t> recrc(std::vector<uint8_t> f);  // below: a frame's CRC made right again

TEST(Telemetry, EveryEscapeDecisionRoundTripsAndUnknownOnesAreRefused) {
  for (uint8_t d = 0; d <= 9; ++d) {
    EscapeDecisionTelemetry e = escape_decision();
    e.decision = static_cast<EscapeDecision>(d);
    ASSERT_TRUE(is_valid(e.decision));
    EXPECT_STRNE(to_string(e.decision), "?");
    const auto f = encode(e);
    ASSERT_EQ(f.size(), frame_bytes(kEscapeDecisionPayloadBytes));
    TelemetryMessage m;
    ASSERT_EQ(decode_telemetry_packet(f.data(), f.size(), m), FrameError::ok);
    EXPECT_EQ(m.escape_decision.decision, e.decision);
  }
  auto bad = encode(escape_decision());
  bad[kFrameHeaderBytes + 7] = 10;  // no decision 10
  TelemetryMessage m;
  EXPECT_EQ(decode_telemetry_packet(recrc(bad).data(), bad.size(), m), FrameError::bad_field);
  bad = encode(escape_decision());
  bad[kFrameHeaderBytes + 6] = 5;  // no command 5
  EXPECT_EQ(decode_telemetry_packet(recrc(bad).data(), bad.size(), m), FrameError::bad_field);
  uint8_t out[32];
  EscapeDecisionTelemetry e = escape_decision();
  e.decision = static_cast<EscapeDecision>(42);
  EXPECT_EQ(encode_telemetry(e, out, sizeof out), 0u);
  e = escape_decision();
  e.command = static_cast<EscapeCommand>(9);
  EXPECT_EQ(encode_telemetry(e, out, sizeof out), 0u);
}

std::vector<uint8_t> recrc(std::vector<uint8_t> f) {
  const uint16_t crc = crc16(f.data() + 2, f.size() - 4);
  f[f.size() - 2] = static_cast<uint8_t>(crc);
  f[f.size() - 1] = static_cast<uint8_t>(crc >> 8);
  return f;
}

TEST(Telemetry, PacketDecoderNamesEachError) {
  TelemetryMessage m;
  m.id = TelemetryId::faults;
  const auto good = encode(status());
  EXPECT_EQ(decode_telemetry_packet(good.data(), good.size() - 1, m), FrameError::truncated);
  auto bad = good;
  bad[0] = 0xA5;  // the detector link's sync: a crossed link
  EXPECT_EQ(decode_telemetry_packet(bad.data(), bad.size(), m), FrameError::bad_sync);
  bad = good;
  bad[10] ^= 0xFF;
  EXPECT_EQ(decode_telemetry_packet(bad.data(), bad.size(), m), FrameError::bad_crc);
  bad = good;
  bad[kFrameHeaderBytes + 4] = 7;  // mode 7 does not exist
  EXPECT_EQ(decode_telemetry_packet(recrc(bad).data(), bad.size(), m), FrameError::bad_field);
  bad = good;
  bad[kFrameHeaderBytes + 5] = 2;  // armed must be 0/1
  EXPECT_EQ(decode_telemetry_packet(recrc(bad).data(), bad.size(), m), FrameError::bad_field);
  EXPECT_EQ(m.id, TelemetryId::faults) << "out is unchanged on error";
  bad = good;
  bad[3] = 0x17;
  EXPECT_EQ(decode_telemetry_packet(bad.data(), bad.size(), m), FrameError::unknown_id);
}

TEST(Telemetry, EncodersRefuseInvalidFieldsAndShortBuffers) {
  uint8_t out[32];
  StatusTelemetry s = status();
  s.mode = static_cast<FlightMode>(9);
  EXPECT_EQ(encode_telemetry(s, out, sizeof out), 0u);
  LgmdTelemetry l = lgmd();
  l.lgmd_flags = 0x80;
  EXPECT_EQ(encode_telemetry(l, out, sizeof out), 0u);
  EXPECT_EQ(encode_telemetry(position(), out, frame_bytes(kPositionPayloadBytes) - 1), 0u);
}

TEST(Telemetry, SaturatingConversionsNeverWrap) {
  EXPECT_EQ(saturate_i16(1e9f), 32767);
  EXPECT_EQ(saturate_i16(-1e9f), -32768);
  EXPECT_EQ(saturate_i16(12.5f), 13);
  EXPECT_EQ(saturate_i16(-12.5f), -13);
  EXPECT_EQ(saturate_i16(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(saturate_i32(3e9f), 2147483647);
  EXPECT_EQ(saturate_i32(-3e9f), -2147483647 - 1);
  EXPECT_EQ(saturate_i32(-1500.4f), -1500);
  EXPECT_EQ(saturate_u16(70000), 65535);
  EXPECT_EQ(saturate_u16(65535), 65535);
  EXPECT_EQ(saturate_u16(7), 7);
}

TEST(TelemetryDecoder, StreamOfAllMessagesWithGarbageAndErrors) {
  std::vector<uint8_t> stream = {0x3C, 0xC3, 0x00};  // garbage before
  const std::vector<std::vector<uint8_t>> frames = {encode(attitude()), encode(position()), encode(motors()),
                                                    encode(status()),   encode(lgmd()),     encode(faults()),
                                                    encode(escape_decision())};
  for (const auto& f : frames) stream.insert(stream.end(), f.begin(), f.end());
  auto corrupt = encode(attitude());
  corrupt[8] ^= 0x10;
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());
  auto bad_mode = encode(status());
  bad_mode[kFrameHeaderBytes + 4] = 200;
  bad_mode = recrc(bad_mode);
  stream.insert(stream.end(), bad_mode.begin(), bad_mode.end());
  stream.insert(stream.end(), frames[0].begin(), frames[0].end());

  TelemetryDecoder d;
  std::vector<TelemetryId> ids;
  for (uint8_t b : stream) {
    if (d.push(b)) ids.push_back(d.message().id);
    while (d.poll()) ids.push_back(d.message().id);
  }
  const std::vector<TelemetryId> expected = {TelemetryId::attitude, TelemetryId::position, TelemetryId::motors,
                                             TelemetryId::status,   TelemetryId::lgmd,     TelemetryId::faults,
                                             TelemetryId::escape_decision, TelemetryId::attitude};
  EXPECT_EQ(ids, expected);
  const auto s = d.stats();
  EXPECT_EQ(s.messages, 8u);
  EXPECT_EQ(s.bad_field, 1u);
  EXPECT_EQ(s.framing.bad_crc, 1u);
  EXPECT_EQ(s.framing.garbage_bytes, 3u + corrupt.size());
}

}  // namespace
