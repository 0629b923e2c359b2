#include "protocols/framing.hpp"

#include "protocols/byte_io.hpp"
#include "protocols/crc16.hpp"

namespace protocols {

namespace {

// Checks the header fields that are known once 5 bytes are in; ok or the
// reason. Order: length bound, version, id, id's length.
FrameError check_header(const FramingSpec& spec, const uint8_t* h) {
  const uint8_t length = h[2];
  if (length > spec.max_payload || length > kFrameMaxPayload) return FrameError::bad_length;
  if (h[4] != spec.version) return FrameError::bad_version;
  const int expected = spec.payload_length(h[3]);
  if (expected < 0) return FrameError::unknown_id;
  if (expected != static_cast<int>(length)) return FrameError::bad_length;
  return FrameError::ok;
}

bool crc_matches(const uint8_t* frame, size_t payload_length) {
  const uint16_t computed = crc16(frame + 2, 3 + payload_length);
  return computed == bytes::get_u16(frame + kFrameHeaderBytes + payload_length);
}

}  // namespace

const char* to_string(FrameError e) {
  switch (e) {
    case FrameError::ok: return "ok";
    case FrameError::truncated: return "truncated";
    case FrameError::bad_sync: return "bad sync bytes";
    case FrameError::bad_length: return "bad length";
    case FrameError::bad_version: return "bad version";
    case FrameError::unknown_id: return "unknown message id";
    case FrameError::bad_crc: return "bad CRC";
    case FrameError::trailing_bytes: return "trailing bytes after CRC";
    case FrameError::bad_field: return "payload field out of range";
  }
  return "?";
}

size_t encode_frame(const FramingSpec& spec, uint8_t id, const uint8_t* payload, size_t n,
                    uint8_t* out, size_t cap) {
  const int expected = spec.payload_length(id);
  if (expected < 0 || static_cast<size_t>(expected) != n || n > spec.max_payload) return 0;
  const size_t total = frame_bytes(n);
  if (out == nullptr || cap < total) return 0;
  out[0] = spec.sync0;
  out[1] = spec.sync1;
  out[2] = static_cast<uint8_t>(n);
  out[3] = id;
  out[4] = spec.version;
  for (size_t i = 0; i < n; ++i) out[kFrameHeaderBytes + i] = payload[i];
  bytes::put_u16(out + kFrameHeaderBytes + n, crc16(out + 2, 3 + n));
  return total;
}

FrameError decode_frame(const FramingSpec& spec, const uint8_t* data, size_t n, RawFrame& out,
                        bool allow_trailing) {
  if (n < 2) return n == 0 || data[0] == spec.sync0 ? FrameError::truncated : FrameError::bad_sync;
  if (data[0] != spec.sync0 || data[1] != spec.sync1) return FrameError::bad_sync;
  if (n < kFrameHeaderBytes) return FrameError::truncated;
  const FrameError header = check_header(spec, data);
  if (header != FrameError::ok) return header;
  const size_t length = data[2];
  const size_t total = frame_bytes(length);
  if (n < total) return FrameError::truncated;
  if (!crc_matches(data, length)) return FrameError::bad_crc;
  if (n > total && !allow_trailing) return FrameError::trailing_bytes;
  out.id = data[3];
  out.version = data[4];
  out.length = static_cast<uint8_t>(length);
  out.payload = data + kFrameHeaderBytes;
  return FrameError::ok;
}

void FrameDecoder::drop(size_t count) {
  for (size_t i = count; i < n_; ++i) buf_[i - count] = buf_[i];
  n_ -= count;
  crc_fail_extent_ = count >= crc_fail_extent_ ? 0 : crc_fail_extent_ - count;
}

bool FrameDecoder::push(uint8_t byte) {
  if (n_ == kFrameMaxBytes) {
    // Cannot happen (parse() never keeps a full buffer), but a fixed buffer
    // must not be trusted to that: make room by dropping the oldest byte.
    ++stats_.garbage_bytes;
    drop(1);
  }
  buf_[n_++] = byte;
  return parse();
}

bool FrameDecoder::poll() { return parse(); }

void FrameDecoder::abort() {
  if (n_ >= 2 && buf_[0] == spec_.sync0 && buf_[1] == spec_.sync1) ++stats_.truncated;
  stats_.garbage_bytes += static_cast<uint32_t>(n_);
  n_ = 0;
  crc_fail_extent_ = 0;
}

bool FrameDecoder::parse() {
  // Each rejection drops exactly one byte, so the loop ends, and a frame
  // starting anywhere inside a rejected candidate is still found.
  while (n_ > 0) {
    if (buf_[0] != spec_.sync0 || (n_ >= 2 && buf_[1] != spec_.sync1)) {
      ++stats_.garbage_bytes;
      drop(1);
      continue;
    }
    if (n_ < kFrameHeaderBytes) return false;
    const FrameError header = check_header(spec_, buf_);
    if (header != FrameError::ok) {
      switch (header) {
        case FrameError::bad_length: ++stats_.bad_length; break;
        case FrameError::bad_version: ++stats_.bad_version; break;
        default: ++stats_.unknown_id; break;
      }
      ++stats_.garbage_bytes;
      drop(1);
      continue;
    }
    const size_t length = buf_[2];
    const size_t total = frame_bytes(length);
    if (n_ < total) return false;
    if (!crc_matches(buf_, length)) {
      ++stats_.bad_crc;
      ++stats_.garbage_bytes;
      drop(1);
      // The candidate's other bytes stay in buf_ for the rescan.
      if (total - 1 > crc_fail_extent_) crc_fail_extent_ = total - 1;
      continue;
    }
    if (crc_fail_extent_ > 0) {
      // This frame began inside a candidate whose CRC failed: that candidate
      // was cut short, not corrupted.
      --stats_.bad_crc;
      ++stats_.truncated;
      crc_fail_extent_ = 0;
    }
    for (size_t i = 0; i < length; ++i) payload_[i] = buf_[kFrameHeaderBytes + i];
    frame_.id = buf_[3];
    frame_.version = buf_[4];
    frame_.length = static_cast<uint8_t>(length);
    frame_.payload = payload_;
    ++stats_.frames_ok;
    drop(total);
    return true;
  }
  return false;
}

}  // namespace protocols
