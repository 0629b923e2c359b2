#pragma once
// Flight controller -> ground station, one frame per nRF24L01 packet (32-byte
// payload, so each frame is at most 32 bytes: 7 bytes of framing and at most
// 25 of payload). The radio has its own CRC, but the frames keep theirs so
// the ground station's byte stream (a receiver dumping packets to a USART or
// a log file) can be resynchronised and checked the same way.
// Framing: protocols/framing.hpp with sync 0xC3 0x3C, version 1.
//
// World frame ENU, body frame x forward, y left, z up (docs/architecture.md).
// Integer fields are fixed-point in the unit their name carries; the FC fills
// them with saturate_i16/i32/u16 (clamped at the type's range, never wrapped)
// and the ground station reads the integers back unchanged.
//
// Payloads (offsets within the payload; every message starts with the FC's
// u32 time_ms, simulated or board time since boot):
//   attitude  (0x10, 16 B): time_ms u32; roll_cdeg, pitch_cdeg, yaw_cdeg i16;
//                           roll_rate_cdegps, pitch_rate_cdegps, yaw_rate_cdegps i16
//   position  (0x11, 22 B): time_ms u32; x_mm, y_mm, z_mm i32; vx_mmps, vy_mmps, vz_mmps i16
//   motors    (0x12, 14 B): time_ms u32; motor_us[4] u16 (ESC pulse width); throttle_permille u16
//   status    (0x13, 12 B): time_ms u32; mode u8 (FlightMode); armed u8 (0/1);
//                           failsafe_flags u16; battery_mv u16; loop_time_us u16
//   lgmd      (0x14, 24 B): time_ms u32; last_command u8 (EscapeCommand); lgmd_flags u8
//                           (detector_link lgmd_flags); detector_status u16;
//                           u,d,l,r potentials f32 (bit-exact from the detector)
//   faults    (0x15, 24 B): time_ms u32; link_crc_errors, link_framing_errors,
//                           link_timeouts, imu_errors, flow_errors, ranger_errors,
//                           radio_tx_failures, bus_timeouts, control_overruns,
//                           escape_commands u16 (saturating counters)
//   escape_decision (0x16, 24 B): what the FC decided about the escape
//                           commands it received, one run of results per entry:
//      0  u32 time_ms           FC time this frame was sent
//      4  u16 decision_index    serial number of the entry (wraps); a resend of
//                               an entry still growing has the same index
//      6  u8  command           EscapeCommand of the results (the detector's)
//      7  u8  decision          EscapeDecision (below)
//      8  u32 first_seq         detector seq of the entry's first result
//     12  u32 last_seq          detector seq of its last result so far
//     16  u32 capture_time_us   detector capture time of first_seq (low 32 bits)
//     20  u16 results           results in the entry (saturating)
//     22  u16 decided_age_ms    time_ms minus the FC time of the first result's
//                               decision (saturating at 65535)
//   An entry holds consecutive received results (in arrival order) with the
//   same command and decision; a result that differs in either starts the
//   next entry. Only results that ask for an escape (a direction, or the
//   collision flag) are entered; results lost or corrupted on the link never
//   reach the FC and appear in no entry.
#include <cstddef>
#include <cstdint>

#include "protocols/detector_link.hpp"
#include "protocols/framing.hpp"

namespace protocols {

constexpr uint8_t kTelemetrySync0 = 0xC3;
constexpr uint8_t kTelemetrySync1 = 0x3C;
constexpr uint8_t kTelemetryVersion = 1;
constexpr size_t kNrf24MaxPayloadBytes = 32;
constexpr size_t kTelemetryMaxPayloadBytes = kNrf24MaxPayloadBytes - kFrameOverheadBytes;  // 25

enum class TelemetryId : uint8_t {
  attitude = 0x10,
  position = 0x11,
  motors = 0x12,
  status = 0x13,
  lgmd = 0x14,
  faults = 0x15,
  escape_decision = 0x16,
};

// Why the FC flew, or did not fly, an escape command it received. The first
// four are the detector link's own checks (fc/command/detector_commands.hpp),
// the next four the flight sequencer's (fc/mission/flight_sequencer.hpp).
enum class EscapeDecision : uint8_t {
  accepted = 0,                 // flown: started, or confirmed the escape being flown
  ignored_duplicate = 1,        // same seq as the last accepted result
  ignored_stale_seq = 2,        // seq before the last accepted result
  ignored_stale_age = 3,        // arrived more than frame_max_age_ms late
  ignored_inconsistent = 4,     // collision flag without a direction, or a direction without it
  ignored_not_flying = 5,       // not in the mission's legs (ground, take-off, landing)
  ignored_failsafe = 6,         // disarmed by the failsafe
  ignored_avoidance_off = 7,    // the console's "avoid off"
  ignored_refractory = 8,       // within escape_refractory_ms of the legs' start or of the last escape
  ignored_other_direction = 9,  // an escape in another direction is being flown (it keeps its first)
};
constexpr bool is_valid(EscapeDecision d) { return static_cast<uint8_t>(d) <= 9; }
constexpr const char* to_string(EscapeDecision d) {
  switch (d) {
    case EscapeDecision::accepted: return "accepted";
    case EscapeDecision::ignored_duplicate: return "ignored_duplicate";
    case EscapeDecision::ignored_stale_seq: return "ignored_stale_seq";
    case EscapeDecision::ignored_stale_age: return "ignored_stale_age";
    case EscapeDecision::ignored_inconsistent: return "ignored_inconsistent";
    case EscapeDecision::ignored_not_flying: return "ignored_not_flying";
    case EscapeDecision::ignored_failsafe: return "ignored_failsafe";
    case EscapeDecision::ignored_avoidance_off: return "ignored_avoidance_off";
    case EscapeDecision::ignored_refractory: return "ignored_refractory";
    case EscapeDecision::ignored_other_direction: return "ignored_other_direction";
  }
  return "?";
}

enum class FlightMode : uint8_t {
  disarmed = 0,
  takeoff = 1,
  hover = 2,
  cruise = 3,
  escape = 4,
  land = 5,
  failsafe = 6,
};
constexpr bool is_valid(FlightMode m) { return static_cast<uint8_t>(m) <= 6; }
constexpr const char* to_string(FlightMode m) {
  switch (m) {
    case FlightMode::disarmed: return "disarmed";
    case FlightMode::takeoff: return "takeoff";
    case FlightMode::hover: return "hover";
    case FlightMode::cruise: return "cruise";
    case FlightMode::escape: return "escape";
    case FlightMode::land: return "land";
    case FlightMode::failsafe: return "failsafe";
  }
  return "?";
}

struct AttitudeTelemetry {
  uint32_t time_ms = 0;
  int16_t roll_cdeg = 0;
  int16_t pitch_cdeg = 0;
  int16_t yaw_cdeg = 0;
  int16_t roll_rate_cdegps = 0;
  int16_t pitch_rate_cdegps = 0;
  int16_t yaw_rate_cdegps = 0;
};

struct PositionTelemetry {
  uint32_t time_ms = 0;
  int32_t x_mm = 0;
  int32_t y_mm = 0;
  int32_t z_mm = 0;
  int16_t vx_mmps = 0;
  int16_t vy_mmps = 0;
  int16_t vz_mmps = 0;
};

struct MotorTelemetry {
  uint32_t time_ms = 0;
  uint16_t motor_us[4] = {};
  uint16_t throttle_permille = 0;
};

struct StatusTelemetry {
  uint32_t time_ms = 0;
  FlightMode mode = FlightMode::disarmed;
  bool armed = false;
  uint16_t failsafe_flags = 0;
  uint16_t battery_mv = 0;
  uint16_t loop_time_us = 0;
};

struct LgmdTelemetry {
  uint32_t time_ms = 0;
  EscapeCommand last_command = EscapeCommand::none;
  uint8_t lgmd_flags = 0;  // protocols::lgmd_flags
  uint16_t detector_status = 0;
  float u_potential = 0.0f;
  float d_potential = 0.0f;
  float l_potential = 0.0f;
  float r_potential = 0.0f;
};

struct FaultTelemetry {
  uint32_t time_ms = 0;
  uint16_t link_crc_errors = 0;
  uint16_t link_framing_errors = 0;
  uint16_t link_timeouts = 0;
  uint16_t imu_errors = 0;
  uint16_t flow_errors = 0;
  uint16_t ranger_errors = 0;
  uint16_t radio_tx_failures = 0;
  uint16_t bus_timeouts = 0;
  uint16_t control_overruns = 0;
  uint16_t escape_commands = 0;
};

struct EscapeDecisionTelemetry {
  uint32_t time_ms = 0;
  uint16_t decision_index = 0;
  EscapeCommand command = EscapeCommand::none;
  EscapeDecision decision = EscapeDecision::accepted;
  uint32_t first_seq = 0;
  uint32_t last_seq = 0;
  uint32_t capture_time_us = 0;  // low 32 bits of the detector's capture time
  uint16_t results = 0;
  uint16_t decided_age_ms = 0;
};

constexpr size_t kAttitudePayloadBytes = 16;
constexpr size_t kPositionPayloadBytes = 22;
constexpr size_t kMotorPayloadBytes = 14;
constexpr size_t kStatusPayloadBytes = 12;
constexpr size_t kLgmdTelemetryPayloadBytes = 24;
constexpr size_t kFaultPayloadBytes = 24;
constexpr size_t kEscapeDecisionPayloadBytes = 24;
static_assert(frame_bytes(kAttitudePayloadBytes) <= kNrf24MaxPayloadBytes);
static_assert(frame_bytes(kPositionPayloadBytes) <= kNrf24MaxPayloadBytes);
static_assert(frame_bytes(kMotorPayloadBytes) <= kNrf24MaxPayloadBytes);
static_assert(frame_bytes(kStatusPayloadBytes) <= kNrf24MaxPayloadBytes);
static_assert(frame_bytes(kLgmdTelemetryPayloadBytes) <= kNrf24MaxPayloadBytes);
static_assert(frame_bytes(kFaultPayloadBytes) <= kNrf24MaxPayloadBytes);
static_assert(frame_bytes(kEscapeDecisionPayloadBytes) <= kNrf24MaxPayloadBytes);
static_assert(4 + 2 + 1 + 1 + 4 + 4 + 4 + 2 + 2 == kEscapeDecisionPayloadBytes, "escape_decision layout above");

// Saturating conversions for the FC's encoders (value in the field's unit).
int16_t saturate_i16(float value);
int32_t saturate_i32(float value);
uint16_t saturate_u16(uint32_t value);

const FramingSpec& telemetry_framing();

// Encoders: one frame into out, its length returned (0 if cap is short).
size_t encode_telemetry(const AttitudeTelemetry& m, uint8_t* out, size_t cap);
size_t encode_telemetry(const PositionTelemetry& m, uint8_t* out, size_t cap);
size_t encode_telemetry(const MotorTelemetry& m, uint8_t* out, size_t cap);
size_t encode_telemetry(const StatusTelemetry& m, uint8_t* out, size_t cap);
size_t encode_telemetry(const LgmdTelemetry& m, uint8_t* out, size_t cap);
size_t encode_telemetry(const FaultTelemetry& m, uint8_t* out, size_t cap);
size_t encode_telemetry(const EscapeDecisionTelemetry& m, uint8_t* out, size_t cap);

// One decoded message: id says which member is valid.
struct TelemetryMessage {
  TelemetryId id = TelemetryId::attitude;
  AttitudeTelemetry attitude;
  PositionTelemetry position;
  MotorTelemetry motors;
  StatusTelemetry status;
  LgmdTelemetry lgmd;
  FaultTelemetry faults;
  EscapeDecisionTelemetry escape_decision;
};

// Decodes the payload of a frame whose framing already checked out. False
// when a field is out of range (mode > 6, armed > 1, command > 4, decision > 9,
// flag bits).
bool decode_telemetry_payload(TelemetryId id, const uint8_t* p, size_t n, TelemetryMessage& out);

// Decodes one radio packet (frame at the start; the radio may pad the rest
// of its 32 bytes). FrameError::ok, or why the packet was rejected
// (bad_field: framing fine, a field out of range); out unchanged on error.
FrameError decode_telemetry_packet(const uint8_t* data, size_t n, TelemetryMessage& out);

struct TelemetryStats {
  FrameStats framing;
  uint32_t messages = 0;
  uint32_t bad_field = 0;
};

// The ground station's streaming decoder.
class TelemetryDecoder {
 public:
  TelemetryDecoder();
  // One byte in; true when message() holds a new message.
  bool push(uint8_t byte);
  bool poll();  // drain frames kept back after a rejected candidate
  void abort() { decoder_.abort(); }
  const TelemetryMessage& message() const { return message_; }
  TelemetryStats stats() const;

 private:
  bool take(bool complete);

  FrameDecoder decoder_;
  TelemetryMessage message_{};
  uint32_t messages_ = 0;
  uint32_t bad_field_ = 0;
};

}  // namespace protocols
