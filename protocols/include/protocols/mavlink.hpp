#pragma once
// MAVLink v2 frames for the ground station's live telemetry (QGroundControl,
// MAVProxy): the five messages the rig sends, encoded field by field from
// the published common.xml definitions. No I/O, no heap.
//
// Frame (v2, unsigned): FD len incompat(0) compat(0) seq sysid compid
// msgid(3 bytes LE) payload[len] crc(2 bytes LE). The CRC is X.25
// (CRC-16/MCRF4XX) over everything after FD up to the payload's end, then
// over the message's CRC_EXTRA byte. Payload fields go largest type first
// (the order the spec sorts them in); trailing zero bytes of the payload are
// cut off as v2 requires, keeping at least one byte.
//
// Messages, with their CRC_EXTRA:
//   HEARTBEAT           #0    50   9 bytes
//   SYS_STATUS          #1   124  31 bytes (no extension fields)
//   ATTITUDE            #30   39  28 bytes
//   LOCAL_POSITION_NED  #32  185  28 bytes
//   NAMED_VALUE_FLOAT   #251 170  18 bytes
//
// Frames: MAVLink is NED world, FRD body; the structs below are already in
// those frames (rig/telemetry_out converts from the rig's ENU / FLU).
#include <cstddef>
#include <cstdint>

namespace protocols::mavlink {

constexpr uint8_t kStxV2 = 0xFD;
constexpr size_t kHeaderBytes = 10;  // STX .. msgid
constexpr size_t kChecksumBytes = 2;
constexpr size_t kMaxPayloadBytes = 255;
constexpr size_t kMaxFrameBytes = kHeaderBytes + kMaxPayloadBytes + kChecksumBytes;

enum class MessageId : uint32_t {
  heartbeat = 0,
  sys_status = 1,
  attitude = 30,
  local_position_ned = 32,
  named_value_float = 251,
};
// CRC_EXTRA of each message (0 for an id this encoder does not know).
uint8_t crc_extra(MessageId id);

// X.25 CRC-16/MCRF4XX, MAVLink's crc_accumulate.
uint16_t crc_accumulate(uint8_t byte, uint16_t crc);
uint16_t crc_x25(const uint8_t* data, size_t n, uint16_t crc = 0xFFFF);

// MAV_TYPE, MAV_AUTOPILOT, MAV_MODE_FLAG, MAV_STATE values used here.
constexpr uint8_t kMavTypeQuadrotor = 2;
constexpr uint8_t kMavAutopilotGeneric = 0;
constexpr uint8_t kModeFlagCustomModeEnabled = 1;
constexpr uint8_t kModeFlagSafetyArmed = 128;
enum class MavState : uint8_t { uninit = 0, boot = 1, calibrating = 2, standby = 3, active = 4, critical = 5,
                                emergency = 6, poweroff = 7 };

struct Heartbeat {
  uint32_t custom_mode = 0;
  uint8_t type = kMavTypeQuadrotor;
  uint8_t autopilot = kMavAutopilotGeneric;
  uint8_t base_mode = 0;
  MavState system_status = MavState::standby;
  uint8_t mavlink_version = 3;
};

struct SysStatus {
  uint32_t sensors_present = 0;
  uint32_t sensors_enabled = 0;
  uint32_t sensors_health = 0;
  uint16_t load_dpercent = 0;       // d% (0..1000) of the main loop
  uint16_t voltage_battery_mv = UINT16_MAX;  // UINT16_MAX: not known
  int16_t current_battery_ca = -1;  // cA; -1: not known
  uint16_t drop_rate_comm_cpercent = 0;
  uint16_t errors_comm = 0;
  uint16_t errors_count[4] = {};
  int8_t battery_remaining_percent = -1;  // -1: not known
};

struct Attitude {
  uint32_t time_boot_ms = 0;
  float roll_rad = 0, pitch_rad = 0, yaw_rad = 0;  // NED / FRD
  float rollspeed_radps = 0, pitchspeed_radps = 0, yawspeed_radps = 0;
};

struct LocalPositionNed {
  uint32_t time_boot_ms = 0;
  float x_m = 0, y_m = 0, z_m = 0;  // north, east, down
  float vx_mps = 0, vy_mps = 0, vz_mps = 0;
};

constexpr size_t kNamedValueNameBytes = 10;
struct NamedValueFloat {
  uint32_t time_boot_ms = 0;
  float value = 0;
  char name[kNamedValueNameBytes] = {};  // not NUL-terminated when all 10 are used
};

// Stamps frames with a sender's system and component id and a sequence
// number that counts every frame it encodes (wrapping at 256).
class Encoder {
 public:
  Encoder(uint8_t system_id, uint8_t component_id) : system_id_(system_id), component_id_(component_id) {}

  // Each writes one frame into out and returns its length (0 when cap is
  // short; the sequence number is then not used up).
  size_t encode(const Heartbeat& m, uint8_t* out, size_t cap);
  size_t encode(const SysStatus& m, uint8_t* out, size_t cap);
  size_t encode(const Attitude& m, uint8_t* out, size_t cap);
  size_t encode(const LocalPositionNed& m, uint8_t* out, size_t cap);
  size_t encode(const NamedValueFloat& m, uint8_t* out, size_t cap);

  uint8_t next_sequence() const { return sequence_; }

 private:
  size_t frame(MessageId id, const uint8_t* payload, size_t n, uint8_t* out, size_t cap);

  uint8_t system_id_;
  uint8_t component_id_;
  uint8_t sequence_ = 0;
};

// Sets a NAMED_VALUE_FLOAT name from text (at most 10 characters are kept,
// the rest of the field zeroed); false when the text is longer than 10.
bool set_name(NamedValueFloat& m, const char* text);

}  // namespace protocols::mavlink
