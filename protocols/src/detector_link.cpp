#include "protocols/detector_link.hpp"

#include "protocols/byte_io.hpp"

namespace protocols {

namespace {

int detector_payload_length(uint8_t id) {
  switch (static_cast<DetectorMessageId>(id)) {
    case DetectorMessageId::lgmd_result: return static_cast<int>(kLgmdResultPayloadBytes);
    case DetectorMessageId::heartbeat: return static_cast<int>(kHeartbeatPayloadBytes);
  }
  return -1;
}

constexpr FramingSpec kDetectorFraming{kDetectorLinkSync0, kDetectorLinkSync1, kDetectorLinkVersion,
                                       static_cast<uint8_t>(kLgmdResultPayloadBytes),
                                       &detector_payload_length};

}  // namespace

const FramingSpec& detector_link_framing() { return kDetectorFraming; }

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
  if (!complete) return Event::none;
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
  }
  ++bad_field_;
  return Event::none;
}

DetectorLinkStats DetectorLinkDecoder::stats() const {
  DetectorLinkStats s;
  s.framing = decoder_.stats();
  s.lgmd_results = lgmd_results_;
  s.heartbeats = heartbeats_;
  s.bad_field = bad_field_;
  return s;
}

}  // namespace protocols
