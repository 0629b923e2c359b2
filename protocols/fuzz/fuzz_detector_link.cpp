// Fuzzes the detector-link stream decoder (the FC's and the detector's) with arbitrary bytes.
// Properties: no crash or UB; every delivered message re-encodes to a valid
// frame that decodes to the same bytes; the counters add up.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "protocols/detector_link.hpp"

using namespace protocols;

namespace {

// Encodes a decoded message, checks the frame's size and that it decodes
// again, and returns what it decoded to; with same_bytes, also that encoding
// that gives the very same bytes.
template <typename Msg>
Msg round_trip(const Msg& m, size_t (*encode)(const Msg&, uint8_t*, size_t),
               bool (*decode_payload)(const uint8_t*, size_t, Msg&), size_t frame_bytes, bool same_bytes) {
  uint8_t a[kDetectorLinkMaxFrameBytes];
  const size_t n = encode(m, a, sizeof a);
  FUZZ_CHECK(n == frame_bytes);
  RawFrame f;
  FUZZ_CHECK(decode_frame(detector_link_framing(), a, n, f) == FrameError::ok);
  Msg back;
  FUZZ_CHECK(decode_payload(f.payload, f.length, back));
  if (same_bytes) {
    uint8_t b[kDetectorLinkMaxFrameBytes];
    FUZZ_CHECK(encode(back, b, sizeof b) == n);
    for (size_t i = 0; i < n; ++i) FUZZ_CHECK(a[i] == b[i]);
  }
  return back;
}

void check_result(const LgmdResult& r) {
  round_trip(r, encode_lgmd_result, decode_lgmd_result_payload, kLgmdResultFrameBytes, true);
}

void check_heartbeat(const Heartbeat& h) {
  const Heartbeat back = round_trip(h, encode_heartbeat, decode_heartbeat_payload, kHeartbeatFrameBytes, false);
  FUZZ_CHECK(back.uptime_us == h.uptime_us && back.frames_dropped == h.frames_dropped);
}

void check_param_set(const LgmdParamSet& s) {
  const LgmdParamSet back =
      round_trip(s, encode_lgmd_param_set, decode_lgmd_param_set_payload, kLgmdParamSetFrameBytes, true);
  FUZZ_CHECK(lgmd_param_set_crc(back) == lgmd_param_set_crc(s));
}

void check_param_ack(const LgmdParamAck& ack) {
  const LgmdParamAck back =
      round_trip(ack, encode_lgmd_param_ack, decode_lgmd_param_ack_payload, kLgmdParamAckFrameBytes, false);
  FUZZ_CHECK(back.seq == ack.seq && back.result == ack.result && back.field == ack.field &&
             back.params_crc == ack.params_crc && back.applied_seq == ack.applied_seq);
}

bool take(DetectorLinkDecoder& d, DetectorLinkDecoder::Event e) {
  if (e == DetectorLinkDecoder::Event::lgmd_result) check_result(d.lgmd_result());
  if (e == DetectorLinkDecoder::Event::heartbeat) check_heartbeat(d.heartbeat());
  if (e == DetectorLinkDecoder::Event::lgmd_param_set) check_param_set(d.param_set());
  if (e == DetectorLinkDecoder::Event::lgmd_param_ack) check_param_ack(d.param_ack());
  return e != DetectorLinkDecoder::Event::none;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  DetectorLinkDecoder d;
  for (size_t i = 0; i < size; ++i)
    if (take(d, d.push(data[i])))
      while (take(d, d.poll())) {
      }
  const DetectorLinkStats s = d.stats();
  FUZZ_CHECK(s.framing.frames_ok == s.lgmd_results + s.heartbeats + s.param_sets + s.param_acks + s.bad_field);

  // The framing layer loses no byte: each is in a frame, dropped as garbage,
  // or still pending.
  FrameDecoder raw(detector_link_framing());
  uint64_t in_frames = 0;
  for (size_t i = 0; i < size; ++i)
    for (bool got = raw.push(data[i]); got; got = raw.poll()) in_frames += frame_bytes(raw.frame().length);
  FUZZ_CHECK(in_frames + raw.stats().garbage_bytes + raw.pending_bytes() == size);
  FUZZ_CHECK(raw.pending_bytes() < kFrameMaxBytes);
  FUZZ_CHECK(raw.stats().frames_ok == s.framing.frames_ok);
  const uint32_t truncated_before = raw.stats().truncated;
  raw.abort();
  FUZZ_CHECK(raw.stats().truncated <= truncated_before + 1 && raw.pending_bytes() == 0);
  // One packet through the single-frame decoder as well.
  RawFrame f;
  (void)decode_frame(detector_link_framing(), data, size, f, true);
  return 0;
}
