#pragma once
// Detector board -> flight controller, over a USART (115200 baud 8N1):
// one LgmdResult per camera frame (30 fps), a Heartbeat at 1 Hz and an
// LgmdParamAck for every LgmdParamSet. Flight controller (or the rig) ->
// detector, on the same USART's other direction: LgmdParamSet, the whole
// C-LGMD parameter set (lgmd::Params), so a board is tuned without
// reflashing. Framing: protocols/framing.hpp with sync 0xA5 0x5A, version 1.
//
// Every float is the model's binary32 value, bit for bit (byte_io.hpp), so
// a decoded result equals lgmd-replay's output exactly.
//
// LgmdResult payload (44 bytes), offsets within the payload:
//   0  u32 seq                 frame sequence number (wraps)
//   4  u64 capture_time_us     detector clock at the camera's frame-complete
//  12  f32 u_potential         U_LGMD (seed eq. 11), kappa scale 0..255
//  16  f32 d_potential         D_LGMD
//  20  f32 l_potential         L_LGMD
//  24  f32 r_potential         R_LGMD
//  28  f32 kappa               kappa_f (seed eq. 10 reading), 0..255
//  32  f32 ffi                 F_f, luminance units per cell
//  36  u8  flags               bit0 spike, bit1 collision, bit2 ffi_active
//  37  u8  escape              EscapeCommand
//  38  u16 status              DetectorStatus bits
//  40  u32 processing_time_us  capture-complete to result-ready
//
// Heartbeat payload (26 bytes):
//   0  u64 uptime_us
//   8  u16 status              DetectorStatus bits
//  10  u32 frames_captured
//  14  u32 frames_processed
//  18  u32 frames_dropped      camera frames not processed (overrun)
//  22  u32 link_tx_dropped     result frames the USART could not take
//
// Link budget at 115200 baud 8N1 (10 bits per byte = 11520 bytes/s):
//   results    30 /s * 51 bytes = 1530 bytes/s
//   heartbeat   1 /s * 33 bytes =   33 bytes/s
//   total                         1563 bytes/s = 13.6 % of the line
//   + param acks (19 bytes each) answer parameter sets, which are sent once
//     before a flight; even at one set per second the total is 1582 bytes/s.
// FC -> detector: one LgmdParamSet (77 bytes, 6.7 ms of the line) per set;
// one per second would be 0.7 % of the line.
// (docs/protocols.md; checked by the static_asserts below).
#include <cstddef>
#include <cstdint>

#include "protocols/escape_command.hpp"
#include "protocols/framing.hpp"

namespace protocols {

constexpr uint8_t kDetectorLinkSync0 = 0xA5;
constexpr uint8_t kDetectorLinkSync1 = 0x5A;
constexpr uint8_t kDetectorLinkVersion = 1;

enum class DetectorMessageId : uint8_t {
  lgmd_result = 0x01,
  heartbeat = 0x02,
  lgmd_param_set = 0x03,  // FC/rig -> detector
  lgmd_param_ack = 0x04,  // detector -> FC
};


// Bits of LgmdResult::flags.
namespace lgmd_flags {
constexpr uint8_t spike = 1u << 0;
constexpr uint8_t collision = 1u << 1;
constexpr uint8_t ffi_active = 1u << 2;
constexpr uint8_t defined = spike | collision | ffi_active;
}  // namespace lgmd_flags

// Bits of the detector status (LgmdResult::status, Heartbeat::status).
namespace detector_status {
constexpr uint16_t camera_not_configured = 1u << 0;  // SCCB set-up failed or pending
constexpr uint16_t camera_stalled = 1u << 1;         // no frame-complete within 2 frame periods
constexpr uint16_t frame_overrun = 1u << 2;          // a frame arrived before the last was processed
constexpr uint16_t link_tx_overflow = 1u << 3;       // a result did not fit the USART FIFO
constexpr uint16_t model_warming_up = 1u << 4;       // fewer than 2 frames seen: no P/I yet
}  // namespace detector_status

struct LgmdResult {
  uint32_t seq = 0;
  uint64_t capture_time_us = 0;
  float u_potential = 0.0f;
  float d_potential = 0.0f;
  float l_potential = 0.0f;
  float r_potential = 0.0f;
  float kappa = 0.0f;
  float ffi = 0.0f;
  bool spike = false;
  bool collision = false;
  bool ffi_active = false;
  EscapeCommand escape = EscapeCommand::none;
  uint16_t status = 0;
  uint32_t processing_time_us = 0;
};

struct Heartbeat {
  uint64_t uptime_us = 0;
  uint16_t status = 0;
  uint32_t frames_captured = 0;
  uint32_t frames_processed = 0;
  uint32_t frames_dropped = 0;
  uint32_t link_tx_dropped = 0;
};

// The parameter set's field list; a change to it is a new layout number.
constexpr uint8_t kLgmdParamLayout = 1;
constexpr size_t kLgmdParamFloatCount = 15;
inline constexpr const char* kLgmdParamFloatNames[kLgmdParamFloatCount] = {
    "w_i",        "c_w",        "delta_c",        "c_de",       "t_de",
    "t_ffi",      "c1",         "c2",             "t_s",        "rise_ratio",
    "rise_smoothing", "rise_floor", "accel_ratio", "speed0_m_s", "frame_rate_hz",
};
// Field indices of LgmdParamSet (header comment), for acks.
namespace param_field {
constexpr uint8_t layout = 0;
constexpr uint8_t normalisation = 1;
constexpr uint8_t selectivity = 2;
constexpr uint8_t escape_policy = 3;
constexpr uint8_t n_sp = 4;
constexpr uint8_t rise_window = 5;
constexpr uint8_t first_float = 6;  // + index into kLgmdParamFloatNames
constexpr uint8_t count = first_float + kLgmdParamFloatCount;
constexpr uint8_t none = 0xFF;
}  // namespace param_field

struct LgmdParamSet {
  uint32_t seq = 0;
  uint8_t layout = kLgmdParamLayout;
  uint8_t normalisation = 0;
  uint8_t selectivity = 0;
  uint8_t escape_policy = 0;
  uint8_t n_sp = 0;
  uint8_t rise_window = 0;
  float floats[kLgmdParamFloatCount] = {};  // kLgmdParamFloatNames order
};

enum class ParamAckResult : uint8_t {
  accepted = 0,
  out_of_range = 1,   // a field outside lgmd::check_params()'s range; `field` names it
  bad_layout = 2,     // layout is not kLgmdParamLayout (field 0)
  model_refused = 3,  // in range, but the model could not be configured with it
};
constexpr bool is_valid(ParamAckResult r) { return static_cast<uint8_t>(r) <= 3; }
const char* to_string(ParamAckResult r);

struct LgmdParamAck {
  uint32_t seq = 0;
  ParamAckResult result = ParamAckResult::accepted;
  uint8_t field = param_field::none;
  uint16_t params_crc = 0;
  uint32_t applied_seq = 0;
};

constexpr size_t kLgmdResultPayloadBytes = 44;
constexpr size_t kHeartbeatPayloadBytes = 26;
constexpr size_t kLgmdParamSetPayloadBytes = 10 + 4 * kLgmdParamFloatCount;
constexpr size_t kLgmdParamAckPayloadBytes = 12;
constexpr size_t kLgmdResultFrameBytes = frame_bytes(kLgmdResultPayloadBytes);      // 51
constexpr size_t kHeartbeatFrameBytes = frame_bytes(kHeartbeatPayloadBytes);        // 33
constexpr size_t kLgmdParamSetFrameBytes = frame_bytes(kLgmdParamSetPayloadBytes);  // 77
constexpr size_t kLgmdParamAckFrameBytes = frame_bytes(kLgmdParamAckPayloadBytes);  // 19
constexpr size_t kDetectorLinkMaxFrameBytes = kLgmdParamSetFrameBytes;
static_assert(kLgmdParamSetPayloadBytes == 70);
static_assert(kLgmdParamSetFrameBytes == 77);
static_assert(kLgmdParamAckFrameBytes == 19);
static_assert(kLgmdParamSetPayloadBytes <= kFrameMaxPayload);

// Link budget (see the header comment).
constexpr uint32_t kDetectorLinkBaud = 115200;
constexpr uint32_t kDetectorLinkBitsPerByte = 10;  // 8N1: start + 8 data + stop
constexpr uint32_t kDetectorLinkFrameRateHz = 30;
constexpr uint32_t kDetectorLinkHeartbeatHz = 1;
constexpr uint32_t kDetectorLinkBytesPerSecond =
    kDetectorLinkFrameRateHz * kLgmdResultFrameBytes + kDetectorLinkHeartbeatHz * kHeartbeatFrameBytes;
constexpr uint32_t kDetectorLinkCapacityBytesPerSecond = kDetectorLinkBaud / kDetectorLinkBitsPerByte;
static_assert(kDetectorLinkBytesPerSecond == 1563);
static_assert(kDetectorLinkCapacityBytesPerSecond == 11520);
// "Room to spare": under a quarter of the line, so retransmissions or a debug
// stream could share it, and a result leaves within 4.4 ms of being ready.
static_assert(kDetectorLinkBytesPerSecond * 4 < kDetectorLinkCapacityBytesPerSecond);
// Parameter traffic, were it as frequent as one set per second.
static_assert(kDetectorLinkBytesPerSecond + kLgmdParamAckFrameBytes == 1582);
static_assert((kDetectorLinkBytesPerSecond + kLgmdParamAckFrameBytes) * 4 < kDetectorLinkCapacityBytesPerSecond);
static_assert(kLgmdParamSetFrameBytes * 100 < kDetectorLinkCapacityBytesPerSecond);

const FramingSpec& detector_link_framing();

// Encoders: write one frame into out, return its length (0 if cap is short).
size_t encode_lgmd_result(const LgmdResult& r, uint8_t* out, size_t cap);
size_t encode_heartbeat(const Heartbeat& h, uint8_t* out, size_t cap);
size_t encode_lgmd_param_set(const LgmdParamSet& s, uint8_t* out, size_t cap);
size_t encode_lgmd_param_ack(const LgmdParamAck& a, uint8_t* out, size_t cap);  // 0 for an undefined result

// CRC-16/CCITT-FALSE of a set's parameter bytes (payload 4..69: everything
// but seq), as the ack reports it: equal CRCs, equal parameters bit for bit.
uint16_t lgmd_param_set_crc(const LgmdParamSet& s);

// Payload decoders (after framing has been checked). False, with out
// unchanged, when a field is out of range (escape > 4, undefined flag bits).
bool decode_lgmd_result_payload(const uint8_t* p, size_t n, LgmdResult& out);
bool decode_heartbeat_payload(const uint8_t* p, size_t n, Heartbeat& out);
bool decode_lgmd_param_set_payload(const uint8_t* p, size_t n, LgmdParamSet& out);  // any field value
bool decode_lgmd_param_ack_payload(const uint8_t* p, size_t n, LgmdParamAck& out);  // result <= 3

struct DetectorLinkStats {
  FrameStats framing;
  uint32_t lgmd_results = 0;
  uint32_t heartbeats = 0;
  uint32_t param_sets = 0;
  uint32_t param_acks = 0;
  uint32_t bad_field = 0;  // CRC good but a field out of range (escape > 4, unknown flag bits, ack result)
};

// Either end's receive side: feed every byte from the USART (the FC sees
// results, heartbeats and acks; the detector sees parameter sets).
class DetectorLinkDecoder {
 public:
  enum class Event : uint8_t { none, lgmd_result, heartbeat, lgmd_param_set, lgmd_param_ack };

  DetectorLinkDecoder();
  // One byte in; says which message (if any) became available.
  Event push(uint8_t byte);
  // Drains frames kept back after a rejected candidate (framing.hpp).
  Event poll();
  // Link reset / hang-up: drops a partial frame (counted as truncated).
  void abort() { decoder_.abort(); }

  const LgmdResult& lgmd_result() const { return result_; }
  const Heartbeat& heartbeat() const { return heartbeat_; }
  const LgmdParamSet& param_set() const { return param_set_; }
  const LgmdParamAck& param_ack() const { return param_ack_; }
  DetectorLinkStats stats() const;

 private:
  Event take(bool complete);

  FrameDecoder decoder_;
  LgmdResult result_{};
  Heartbeat heartbeat_{};
  LgmdParamSet param_set_{};
  LgmdParamAck param_ack_{};
  uint32_t lgmd_results_ = 0;
  uint32_t heartbeats_ = 0;
  uint32_t param_sets_ = 0;
  uint32_t param_acks_ = 0;
  uint32_t bad_field_ = 0;
};

}  // namespace protocols
