#include "protocols/detector_link.hpp"

#include "protocols/byte_io.hpp"
#include "protocols/crc16.hpp"

namespace protocols {

namespace {

int detector_payload_length(uint8_t id) {
  switch (static_cast<DetectorMessageId>(id)) {
    case DetectorMessageId::lgmd_result: return static_cast<int>(kLgmdResultPayloadBytes);
    case DetectorMessageId::heartbeat: return static_cast<int>(kHeartbeatPayloadBytes);
    case DetectorMessageId::lgmd_param_set: return static_cast<int>(kLgmdParamSetPayloadBytes);
    case DetectorMessageId::lgmd_param_ack: return static_cast<int>(kLgmdParamAckPayloadBytes);
  }
  return -1;
}

constexpr FramingSpec kDetectorFraming{kDetectorLinkSync0, kDetectorLinkSync1, kDetectorLinkVersion,
                                       static_cast<uint8_t>(kLgmdParamSetPayloadBytes),
                                       &detector_payload_length};

}  // namespace

const FramingSpec& detector_link_framing() { return kDetectorFraming; }

const char* to_string(ParamAckResult r) {
  switch (r) {
    case ParamAckResult::accepted: return "accepted";
    case ParamAckResult::out_of_range: return "out_of_range";
    case ParamAckResult::bad_layout: return "bad_layout";
    case ParamAckResult::model_refused: return "model_refused";
  }
  return "unknown";
}

namespace {

void put_param_set(const LgmdParamSet& s, uint8_t* p) {
  using namespace bytes;
  put_u32(p + 0, s.seq);
  put_u8(p + 4, s.layout);
  put_u8(p + 5, s.normalisation);
  put_u8(p + 6, s.selectivity);
  put_u8(p + 7, s.escape_policy);
  put_u8(p + 8, s.n_sp);
  put_u8(p + 9, s.rise_window);
  for (size_t i = 0; i < kLgmdParamFloatCount; ++i) put_f32(p + 10 + 4 * i, s.floats[i]);
}

}  // namespace

uint16_t lgmd_param_set_crc(const LgmdParamSet& s) {
  uint8_t p[kLgmdParamSetPayloadBytes];
  put_param_set(s, p);
  return crc16(p + 4, sizeof p - 4);
}

size_t encode_lgmd_param_set(const LgmdParamSet& s, uint8_t* out, size_t cap) {
  uint8_t p[kLgmdParamSetPayloadBytes];
  put_param_set(s, p);
  return encode_frame(kDetectorFraming, static_cast<uint8_t>(DetectorMessageId::lgmd_param_set), p,
                      sizeof p, out, cap);
}

size_t encode_lgmd_param_ack(const LgmdParamAck& a, uint8_t* out, size_t cap) {
  using namespace bytes;
  if (!is_valid(a.result)) return 0;
  uint8_t p[kLgmdParamAckPayloadBytes];
  put_u32(p + 0, a.seq);
  put_u8(p + 4, static_cast<uint8_t>(a.result));
  put_u8(p + 5, a.field);
  put_u16(p + 6, a.params_crc);
  put_u32(p + 8, a.applied_seq);
  return encode_frame(kDetectorFraming, static_cast<uint8_t>(DetectorMessageId::lgmd_param_ack), p,
                      sizeof p, out, cap);
}

bool decode_lgmd_param_set_payload(const uint8_t* p, size_t n, LgmdParamSet& out) {
  using namespace bytes;
  if (n != kLgmdParamSetPayloadBytes) return false;
  out.seq = get_u32(p + 0);
  out.layout = get_u8(p + 4);
  out.normalisation = get_u8(p + 5);
  out.selectivity = get_u8(p + 6);
  out.escape_policy = get_u8(p + 7);
  out.n_sp = get_u8(p + 8);
  out.rise_window = get_u8(p + 9);
  for (size_t i = 0; i < kLgmdParamFloatCount; ++i) out.floats[i] = get_f32(p + 10 + 4 * i);
  return true;
}

bool decode_lgmd_param_ack_payload(const uint8_t* p, size_t n, LgmdParamAck& out) {
  using namespace bytes;
  if (n != kLgmdParamAckPayloadBytes) return false;
  const auto result = static_cast<ParamAckResult>(get_u8(p + 4));
  if (!is_valid(result)) return false;
  out.seq = get_u32(p + 0);
  out.result = result;
  out.field = get_u8(p + 5);
  out.params_crc = get_u16(p + 6);
  out.applied_seq = get_u32(p + 8);
  return true;
}

size_t encode_lgmd_result(const LgmdResult& r, uint8_t* out, size_t cap) {
  using namespace bytes;
  uint8_t p[kLgmdResultPayloadBytes];
  put_u32(p + 0, r.seq);
  put_u64(p + 4, r.capture_time_us);
  put_f32(p + 12, r.u_potential);
  put_f32(p + 16, r.d_potential);
  put_f32(p + 20, r.l_potential);
  put_f32(p + 24, r.r_potential);
  put_f32(p + 28, r.kappa);
  put_f32(p + 32, r.ffi);
  uint8_t flags = 0;
  if (r.spike) flags |= lgmd_flags::spike;
  if (r.collision) flags |= lgmd_flags::collision;
  if (r.ffi_active) flags |= lgmd_flags::ffi_active;
  put_u8(p + 36, flags);
  put_u8(p + 37, static_cast<uint8_t>(r.escape));
  put_u16(p + 38, r.status);
  put_u32(p + 40, r.processing_time_us);
  if (!is_valid(r.escape)) return 0;
  return encode_frame(kDetectorFraming, static_cast<uint8_t>(DetectorMessageId::lgmd_result), p,
                      sizeof p, out, cap);
}

size_t encode_heartbeat(const Heartbeat& h, uint8_t* out, size_t cap) {
  using namespace bytes;
  uint8_t p[kHeartbeatPayloadBytes];
  put_u64(p + 0, h.uptime_us);
  put_u16(p + 8, h.status);
  put_u32(p + 10, h.frames_captured);
  put_u32(p + 14, h.frames_processed);
  put_u32(p + 18, h.frames_dropped);
  put_u32(p + 22, h.link_tx_dropped);
  return encode_frame(kDetectorFraming, static_cast<uint8_t>(DetectorMessageId::heartbeat), p,
                      sizeof p, out, cap);
}

bool decode_lgmd_result_payload(const uint8_t* p, size_t n, LgmdResult& out) {
  using namespace bytes;
  if (n != kLgmdResultPayloadBytes) return false;
  const uint8_t flags = get_u8(p + 36);
  const auto escape = static_cast<EscapeCommand>(get_u8(p + 37));
  if ((flags & ~lgmd_flags::defined) != 0 || !is_valid(escape)) return false;
  LgmdResult r;
  r.seq = get_u32(p + 0);
  r.capture_time_us = get_u64(p + 4);
  r.u_potential = get_f32(p + 12);
  r.d_potential = get_f32(p + 16);
  r.l_potential = get_f32(p + 20);
  r.r_potential = get_f32(p + 24);
  r.kappa = get_f32(p + 28);
  r.ffi = get_f32(p + 32);
  r.spike = (flags & lgmd_flags::spike) != 0;
  r.collision = (flags & lgmd_flags::collision) != 0;
  r.ffi_active = (flags & lgmd_flags::ffi_active) != 0;
  r.escape = escape;
  r.status = get_u16(p + 38);
  r.processing_time_us = get_u32(p + 40);
  out = r;
  return true;
}

bool decode_heartbeat_payload(const uint8_t* p, size_t n, Heartbeat& out) {
  using namespace bytes;
  if (n != kHeartbeatPayloadBytes) return false;
  out.uptime_us = get_u64(p + 0);
  out.status = get_u16(p + 8);
  out.frames_captured = get_u32(p + 10);
  out.frames_processed = get_u32(p + 14);
  out.frames_dropped = get_u32(p + 18);
  out.link_tx_dropped = get_u32(p + 22);
  return true;
}

DetectorLinkDecoder::DetectorLinkDecoder() : decoder_(kDetectorFraming) {}

DetectorLinkDecoder::Event DetectorLinkDecoder::push(uint8_t byte) { return take(decoder_.push(byte)); }

DetectorLinkDecoder::Event DetectorLinkDecoder::poll() { return take(decoder_.poll()); }

DetectorLinkDecoder::Event DetectorLinkDecoder::take(bool complete) {
  // A frame whose fields are bad is counted and passed over, and the next
  // frame already complete in the buffer is taken at once: a rescan can
  // complete several frames on one byte, and a caller stops polling at
  // none, so returning none here would hold a good frame (an escape
  // command) until the link's next byte, which may never come.
  for (; complete; complete = decoder_.poll()) {
    const RawFrame& f = decoder_.frame();
    switch (static_cast<DetectorMessageId>(f.id)) {
      case DetectorMessageId::lgmd_result:
        if (decode_lgmd_result_payload(f.payload, f.length, result_)) {
          ++lgmd_results_;
          return Event::lgmd_result;
        }
        break;
      case DetectorMessageId::heartbeat:
        if (decode_heartbeat_payload(f.payload, f.length, heartbeat_)) {
          ++heartbeats_;
          return Event::heartbeat;
        }
        break;
      case DetectorMessageId::lgmd_param_set:
        if (decode_lgmd_param_set_payload(f.payload, f.length, param_set_)) {
          ++param_sets_;
          return Event::lgmd_param_set;
        }
        break;
      case DetectorMessageId::lgmd_param_ack:
        if (decode_lgmd_param_ack_payload(f.payload, f.length, param_ack_)) {
          ++param_acks_;
          return Event::lgmd_param_ack;
        }
        break;
    }
    ++bad_field_;
  }
  return Event::none;
}

DetectorLinkStats DetectorLinkDecoder::stats() const {
  DetectorLinkStats s;
  s.framing = decoder_.stats();
  s.lgmd_results = lgmd_results_;
  s.heartbeats = heartbeats_;
  s.param_sets = param_sets_;
  s.param_acks = param_acks_;
  s.bad_field = bad_field_;
  return s;
}

}  // namespace protocols
