// Fuzzes the ground station's telemetry decoders (stream and single packet).
// Properties: no crash or UB; a packet that decodes re-encodes to the same
// frame bytes; the stream decoder delivers only messages that re-encode.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "protocols/telemetry.hpp"

using namespace protocols;

namespace {

size_t reencode(const TelemetryMessage& m, uint8_t* out, size_t cap) {
  switch (m.id) {
    case TelemetryId::attitude: return encode_telemetry(m.attitude, out, cap);
    case TelemetryId::position: return encode_telemetry(m.position, out, cap);
    case TelemetryId::motors: return encode_telemetry(m.motors, out, cap);
    case TelemetryId::status: return encode_telemetry(m.status, out, cap);
    case TelemetryId::lgmd: return encode_telemetry(m.lgmd, out, cap);
    case TelemetryId::faults: return encode_telemetry(m.faults, out, cap);
    case TelemetryId::escape_decision: return encode_telemetry(m.escape_decision, out, cap);
  }
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  uint8_t out[kNrf24MaxPayloadBytes];
  TelemetryMessage packet;
  if (decode_telemetry_packet(data, size, packet) == FrameError::ok) {
    const size_t n = reencode(packet, out, sizeof out);
    FUZZ_CHECK(n > 0 && n <= kNrf24MaxPayloadBytes && n <= size);
    for (size_t i = 0; i < n; ++i) FUZZ_CHECK(out[i] == data[i]);
  }
  TelemetryDecoder d;
  uint32_t delivered = 0;
  for (size_t i = 0; i < size; ++i) {
    bool got = d.push(data[i]);
    while (got) {
      ++delivered;
      FUZZ_CHECK(reencode(d.message(), out, sizeof out) > 0);
      got = d.poll();
    }
  }
  const TelemetryStats s = d.stats();
  FUZZ_CHECK(s.messages == delivered);
  FUZZ_CHECK(s.framing.frames_ok == s.messages + s.bad_field);
  return 0;
}
