#include "protocols/telemetry.hpp"

#include "protocols/byte_io.hpp"

namespace protocols {

namespace {

int telemetry_payload_length(uint8_t id) {
  switch (static_cast<TelemetryId>(id)) {
    case TelemetryId::attitude: return static_cast<int>(kAttitudePayloadBytes);
    case TelemetryId::position: return static_cast<int>(kPositionPayloadBytes);
    case TelemetryId::motors: return static_cast<int>(kMotorPayloadBytes);
    case TelemetryId::status: return static_cast<int>(kStatusPayloadBytes);
    case TelemetryId::lgmd: return static_cast<int>(kLgmdTelemetryPayloadBytes);
    case TelemetryId::faults: return static_cast<int>(kFaultPayloadBytes);
    case TelemetryId::escape_decision: return static_cast<int>(kEscapeDecisionPayloadBytes);
  }
  return -1;
}

constexpr FramingSpec kTelemetryFraming{kTelemetrySync0, kTelemetrySync1, kTelemetryVersion,
                                        static_cast<uint8_t>(kTelemetryMaxPayloadBytes),
                                        &telemetry_payload_length};

size_t emit(TelemetryId id, const uint8_t* p, size_t n, uint8_t* out, size_t cap) {
  return encode_frame(kTelemetryFraming, static_cast<uint8_t>(id), p, n, out, cap);
}

}  // namespace

int16_t saturate_i16(float value) {
  if (!(value == value)) return 0;  // NaN: no meaningful reading
  if (value >= 32767.0f) return 32767;
  if (value <= -32768.0f) return -32768;
  return static_cast<int16_t>(value < 0.0f ? value - 0.5f : value + 0.5f);
}

int32_t saturate_i32(float value) {
  if (!(value == value)) return 0;
  // 2147483647 is not representable in binary32; 2^31 is the first value out of range.
  if (value >= 2147483648.0f) return 2147483647;
  if (value <= -2147483648.0f) return static_cast<int32_t>(-2147483647 - 1);
  const float rounded = value < 0.0f ? value - 0.5f : value + 0.5f;
  if (rounded >= 2147483648.0f) return 2147483647;
  if (rounded <= -2147483648.0f) return static_cast<int32_t>(-2147483647 - 1);
  return static_cast<int32_t>(rounded);
}

uint16_t saturate_u16(uint32_t value) { return value > 0xFFFFu ? 0xFFFFu : static_cast<uint16_t>(value); }

const FramingSpec& telemetry_framing() { return kTelemetryFraming; }

size_t encode_telemetry(const AttitudeTelemetry& m, uint8_t* out, size_t cap) {
  using namespace bytes;
  uint8_t p[kAttitudePayloadBytes];
  put_u32(p + 0, m.time_ms);
  put_i16(p + 4, m.roll_cdeg);
  put_i16(p + 6, m.pitch_cdeg);
  put_i16(p + 8, m.yaw_cdeg);
  put_i16(p + 10, m.roll_rate_cdegps);
  put_i16(p + 12, m.pitch_rate_cdegps);
  put_i16(p + 14, m.yaw_rate_cdegps);
  return emit(TelemetryId::attitude, p, sizeof p, out, cap);
}

size_t encode_telemetry(const PositionTelemetry& m, uint8_t* out, size_t cap) {
  using namespace bytes;
  uint8_t p[kPositionPayloadBytes];
  put_u32(p + 0, m.time_ms);
  put_i32(p + 4, m.x_mm);
  put_i32(p + 8, m.y_mm);
  put_i32(p + 12, m.z_mm);
  put_i16(p + 16, m.vx_mmps);
  put_i16(p + 18, m.vy_mmps);
  put_i16(p + 20, m.vz_mmps);
  return emit(TelemetryId::position, p, sizeof p, out, cap);
}

size_t encode_telemetry(const MotorTelemetry& m, uint8_t* out, size_t cap) {
  using namespace bytes;
  uint8_t p[kMotorPayloadBytes];
  put_u32(p + 0, m.time_ms);
  for (int i = 0; i < 4; ++i) put_u16(p + 4 + 2 * i, m.motor_us[i]);
  put_u16(p + 12, m.throttle_permille);
  return emit(TelemetryId::motors, p, sizeof p, out, cap);
}

size_t encode_telemetry(const StatusTelemetry& m, uint8_t* out, size_t cap) {
  using namespace bytes;
  if (!is_valid(m.mode)) return 0;
  uint8_t p[kStatusPayloadBytes];
  put_u32(p + 0, m.time_ms);
  put_u8(p + 4, static_cast<uint8_t>(m.mode));
  put_u8(p + 5, m.armed ? 1 : 0);
  put_u16(p + 6, m.failsafe_flags);
  put_u16(p + 8, m.battery_mv);
  put_u16(p + 10, m.loop_time_us);
  return emit(TelemetryId::status, p, sizeof p, out, cap);
}

size_t encode_telemetry(const LgmdTelemetry& m, uint8_t* out, size_t cap) {
  using namespace bytes;
  if (!is_valid(m.last_command) || (m.lgmd_flags & ~lgmd_flags::defined) != 0) return 0;
  uint8_t p[kLgmdTelemetryPayloadBytes];
  put_u32(p + 0, m.time_ms);
  put_u8(p + 4, static_cast<uint8_t>(m.last_command));
  put_u8(p + 5, m.lgmd_flags);
  put_u16(p + 6, m.detector_status);
  put_f32(p + 8, m.u_potential);
  put_f32(p + 12, m.d_potential);
  put_f32(p + 16, m.l_potential);
  put_f32(p + 20, m.r_potential);
  return emit(TelemetryId::lgmd, p, sizeof p, out, cap);
}

size_t encode_telemetry(const FaultTelemetry& m, uint8_t* out, size_t cap) {
  using namespace bytes;
  uint8_t p[kFaultPayloadBytes];
  put_u32(p + 0, m.time_ms);
  const uint16_t counters[10] = {m.link_crc_errors, m.link_framing_errors, m.link_timeouts,
                                 m.imu_errors,      m.flow_errors,         m.ranger_errors,
                                 m.radio_tx_failures, m.bus_timeouts,      m.control_overruns,
                                 m.escape_commands};
  for (int i = 0; i < 10; ++i) put_u16(p + 4 + 2 * i, counters[i]);
  return emit(TelemetryId::faults, p, sizeof p, out, cap);
}

size_t encode_telemetry(const EscapeDecisionTelemetry& m, uint8_t* out, size_t cap) {
  using namespace bytes;
  if (!is_valid(m.command) || !is_valid(m.decision)) return 0;
  uint8_t p[kEscapeDecisionPayloadBytes];
  put_u32(p + 0, m.time_ms);
  put_u16(p + 4, m.decision_index);
  put_u8(p + 6, static_cast<uint8_t>(m.command));
  put_u8(p + 7, static_cast<uint8_t>(m.decision));
  put_u32(p + 8, m.first_seq);
  put_u32(p + 12, m.last_seq);
  put_u32(p + 16, m.capture_time_us);
  put_u16(p + 20, m.results);
  put_u16(p + 22, m.decided_age_ms);
  return emit(TelemetryId::escape_decision, p, sizeof p, out, cap);
}

bool decode_telemetry_payload(TelemetryId id, const uint8_t* p, size_t n, TelemetryMessage& out) {
  using namespace bytes;
  const int expected = telemetry_payload_length(static_cast<uint8_t>(id));
  if (expected < 0 || static_cast<size_t>(expected) != n) return false;
  switch (id) {
    case TelemetryId::attitude: {
      AttitudeTelemetry& m = out.attitude;
      m.time_ms = get_u32(p + 0);
      m.roll_cdeg = get_i16(p + 4);
      m.pitch_cdeg = get_i16(p + 6);
      m.yaw_cdeg = get_i16(p + 8);
      m.roll_rate_cdegps = get_i16(p + 10);
      m.pitch_rate_cdegps = get_i16(p + 12);
      m.yaw_rate_cdegps = get_i16(p + 14);
      break;
    }
    case TelemetryId::position: {
      PositionTelemetry& m = out.position;
      m.time_ms = get_u32(p + 0);
      m.x_mm = get_i32(p + 4);
      m.y_mm = get_i32(p + 8);
      m.z_mm = get_i32(p + 12);
      m.vx_mmps = get_i16(p + 16);
      m.vy_mmps = get_i16(p + 18);
      m.vz_mmps = get_i16(p + 20);
      break;
    }
    case TelemetryId::motors: {
      MotorTelemetry& m = out.motors;
      m.time_ms = get_u32(p + 0);
      for (int i = 0; i < 4; ++i) m.motor_us[i] = get_u16(p + 4 + 2 * i);
      m.throttle_permille = get_u16(p + 12);
      break;
    }
    case TelemetryId::status: {
      const uint8_t mode = get_u8(p + 4);
      const uint8_t armed = get_u8(p + 5);
      if (!is_valid(static_cast<FlightMode>(mode)) || armed > 1) return false;
      StatusTelemetry& m = out.status;
      m.time_ms = get_u32(p + 0);
      m.mode = static_cast<FlightMode>(mode);
      m.armed = armed == 1;
      m.failsafe_flags = get_u16(p + 6);
      m.battery_mv = get_u16(p + 8);
      m.loop_time_us = get_u16(p + 10);
      break;
    }
    case TelemetryId::lgmd: {
      const auto command = static_cast<EscapeCommand>(get_u8(p + 4));
      const uint8_t flags = get_u8(p + 5);
      if (!is_valid(command) || (flags & ~lgmd_flags::defined) != 0) return false;
      LgmdTelemetry& m = out.lgmd;
      m.time_ms = get_u32(p + 0);
      m.last_command = command;
      m.lgmd_flags = flags;
      m.detector_status = get_u16(p + 6);
      m.u_potential = get_f32(p + 8);
      m.d_potential = get_f32(p + 12);
      m.l_potential = get_f32(p + 16);
      m.r_potential = get_f32(p + 20);
      break;
    }
    case TelemetryId::faults: {
      FaultTelemetry& m = out.faults;
      m.time_ms = get_u32(p + 0);
      uint16_t* counters[10] = {&m.link_crc_errors, &m.link_framing_errors, &m.link_timeouts,
                                &m.imu_errors,      &m.flow_errors,         &m.ranger_errors,
                                &m.radio_tx_failures, &m.bus_timeouts,      &m.control_overruns,
                                &m.escape_commands};
      for (int i = 0; i < 10; ++i) *counters[i] = get_u16(p + 4 + 2 * i);
      break;
    }
    case TelemetryId::escape_decision: {
      const auto command = static_cast<EscapeCommand>(get_u8(p + 6));
      const auto decision = static_cast<EscapeDecision>(get_u8(p + 7));
      if (!is_valid(command) || !is_valid(decision)) return false;
      EscapeDecisionTelemetry& m = out.escape_decision;
      m.time_ms = get_u32(p + 0);
      m.decision_index = get_u16(p + 4);
      m.command = command;
      m.decision = decision;
      m.first_seq = get_u32(p + 8);
      m.last_seq = get_u32(p + 12);
      m.capture_time_us = get_u32(p + 16);
      m.results = get_u16(p + 20);
      m.decided_age_ms = get_u16(p + 22);
      break;
    }
  }
  out.id = id;
  return true;
}

FrameError decode_telemetry_packet(const uint8_t* data, size_t n, TelemetryMessage& out) {
  RawFrame f;
  const FrameError e = decode_frame(kTelemetryFraming, data, n, f, /*allow_trailing=*/true);
  if (e != FrameError::ok) return e;
  TelemetryMessage decoded = out;
  if (!decode_telemetry_payload(static_cast<TelemetryId>(f.id), f.payload, f.length, decoded)) {
    return FrameError::bad_field;
  }
  out = decoded;
  return e;
}

TelemetryDecoder::TelemetryDecoder() : decoder_(kTelemetryFraming) {}

bool TelemetryDecoder::push(uint8_t byte) { return take(decoder_.push(byte)); }

bool TelemetryDecoder::poll() { return take(decoder_.poll()); }

bool TelemetryDecoder::take(bool complete) {
  if (!complete) return false;
  const RawFrame& f = decoder_.frame();
  TelemetryMessage decoded = message_;
  if (!decode_telemetry_payload(static_cast<TelemetryId>(f.id), f.payload, f.length, decoded)) {
    ++bad_field_;
    return false;
  }
  message_ = decoded;
  ++messages_;
  return true;
}

TelemetryStats TelemetryDecoder::stats() const {
  TelemetryStats s;
  s.framing = decoder_.stats();
  s.messages = messages_;
  s.bad_field = bad_field_;
  return s;
}

}  // namespace protocols
