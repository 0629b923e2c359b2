#pragma once
// The byte-stream framing shared by the detector link (USART) and the
// telemetry link (nRF24L01 packets, or the ground station's byte stream):
//
//   offset  size  field
//   0       1     sync0                       (link-specific)
//   1       1     sync1                       (link-specific)
//   2       1     payload length N            (must equal the id's length)
//   3       1     message id                  (link-specific)
//   4       1     format version              (link-specific)
//   5       N     payload                     (little-endian fields)
//   5+N     2     CRC-16/CCITT-FALSE, little-endian, over bytes 2 .. 5+N-1
//
// The CRC covers length, id and version so that a corrupted header is caught
// even when the sync bytes survive. Two sync bytes make a false start in
// random data a 1-in-65536 event per byte; when a candidate frame fails
// (bad length/id/version/CRC) the decoder drops only its first byte and
// rescans the rest, so a real frame that began inside the rejected one (a
// truncated frame followed by a good one, or a sync pattern inside a payload)
// is still found.
#include <cstddef>
#include <cstdint>

namespace protocols {

constexpr size_t kFrameHeaderBytes = 5;
constexpr size_t kFrameCrcBytes = 2;
constexpr size_t kFrameOverheadBytes = kFrameHeaderBytes + kFrameCrcBytes;
constexpr size_t kFrameMaxPayload = 80;  // the largest: the detector link's LgmdParamSet (70)
constexpr size_t kFrameMaxBytes = kFrameOverheadBytes + kFrameMaxPayload;

constexpr size_t frame_bytes(size_t payload_bytes) { return kFrameOverheadBytes + payload_bytes; }

// What distinguishes one link's frames from another's.
struct FramingSpec {
  uint8_t sync0;
  uint8_t sync1;
  uint8_t version;
  uint8_t max_payload;  // <= kFrameMaxPayload
  // Payload length the message id must have, or -1 when the id is unknown.
  int (*payload_length)(uint8_t id);
};

// Writes one frame into out; returns its length, or 0 if cap is too small, the
// payload length is not the id's length, or the id is unknown.
size_t encode_frame(const FramingSpec& spec, uint8_t id, const uint8_t* payload, size_t n,
                    uint8_t* out, size_t cap);

// A decoded frame. payload points into the decoder (valid until its next
// push/poll) or into the caller's packet (decode_frame).
struct RawFrame {
  uint8_t id = 0;
  uint8_t version = 0;
  uint8_t length = 0;
  const uint8_t* payload = nullptr;
};

// Why a single packet (one nRF24L01 payload, one golden vector) was rejected.
enum class FrameError : uint8_t {
  ok = 0,
  truncated,       // fewer bytes than header + length + CRC
  bad_sync,        // first two bytes are not this link's sync bytes
  bad_length,      // length byte above max_payload or not the id's length
  bad_version,     // version byte is not this link's version
  unknown_id,      // message id not defined on this link
  bad_crc,         // CRC mismatch
  trailing_bytes,  // bytes after the CRC (decode_frame only)
  bad_field,       // frame intact but a payload field out of range (message decoders)
};
const char* to_string(FrameError e);

// Decodes exactly one frame occupying data[0..n) (a radio packet may be
// padded: pass the frame's extent, or use allow_trailing).
FrameError decode_frame(const FramingSpec& spec, const uint8_t* data, size_t n, RawFrame& out,
                        bool allow_trailing = false);

// Every way a byte stream can fail, counted once per rejected candidate frame.
struct FrameStats {
  uint32_t frames_ok = 0;
  uint32_t bad_length = 0;
  uint32_t bad_version = 0;
  uint32_t unknown_id = 0;
  uint32_t bad_crc = 0;        // CRC mismatch over a frame's full extent (corrupted bytes)
  // A frame cut short: its CRC failed because a valid frame started inside its
  // extent (bytes lost on the line, or a sender reset mid-frame), or it was
  // partial when abort() was called.
  uint32_t truncated = 0;
  uint32_t garbage_bytes = 0;  // bytes not part of a CRC-valid frame (noise, rejected candidates)
};

// Streaming decoder: one byte at a time, fixed buffer, never allocates.
class FrameDecoder {
 public:
  explicit FrameDecoder(const FramingSpec& spec) : spec_(spec) {}

  // Feeds one byte. True when a valid frame is complete; read it with frame().
  bool push(uint8_t byte);
  // After push() returned true, bytes kept back from a rejected frame may hold
  // another complete frame: call poll() until it returns false to drain them
  // (push() also drains them, one frame per call, so no frame is ever lost).
  bool poll();
  // End of stream or link reset (hang-up, long idle gap): drops every byte
  // held; a partial frame among them counts as truncated. Drain with poll()
  // first.
  void abort();
  // Bytes held that do not yet form a complete frame.
  size_t pending_bytes() const { return n_; }

  const RawFrame& frame() const { return frame_; }
  const FrameStats& stats() const { return stats_; }

 private:
  bool parse();
  void drop(size_t count);

  FramingSpec spec_;
  uint8_t buf_[kFrameMaxBytes] = {};
  size_t n_ = 0;
  // Bytes at the front of buf_ that belonged to the last candidate whose CRC
  // failed; a valid frame found among them makes that failure a truncation.
  size_t crc_fail_extent_ = 0;
  uint8_t payload_[kFrameMaxPayload] = {};
  RawFrame frame_{};
  FrameStats stats_{};
};

}  // namespace protocols
