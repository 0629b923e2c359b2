#include "protocols/can_record.hpp"

#include "protocols/byte_io.hpp"
#include "protocols/socketcan_id.hpp"

namespace protocols {

const char* to_string(CanRecordError e) {
  switch (e) {
    case CanRecordError::ok: return "ok";
    case CanRecordError::short_buffer: return "record shorter than 16 bytes";
    case CanRecordError::error_frame: return "error frame (CAN_ERR_FLAG)";
    case CanRecordError::bad_std_id: return "standard id above 0x7FF";
    case CanRecordError::bad_dlc: return "dlc above 8";
    case CanRecordError::bad_padding: return "padding bytes 5..7 not zero";
  }
  return "?";
}

size_t encode_can_record(const CanFrame& f, uint8_t* out, size_t cap) {
  if (out == nullptr || cap < kCanRecordBytes || !is_valid(f)) return 0;
  bytes::put_u32(out, to_socketcan_id(f));
  out[4] = f.dlc;
  out[5] = out[6] = out[7] = 0;
  for (size_t i = 0; i < 8; ++i) out[8 + i] = i < f.dlc ? f.data[i] : 0;
  return kCanRecordBytes;
}

CanRecordError decode_can_record(const uint8_t* in, size_t n, CanFrame& out) {
  if (in == nullptr || n < kCanRecordBytes) return CanRecordError::short_buffer;
  CanFrame f;
  switch (from_socketcan_id(bytes::get_u32(in), f)) {
    case SocketCanIdResult::ok: break;
    case SocketCanIdResult::error_frame: return CanRecordError::error_frame;
    case SocketCanIdResult::bad_std_id: return CanRecordError::bad_std_id;
  }
  if (in[4] > kLinuxCanMaxDlen) return CanRecordError::bad_dlc;
  if (in[5] != 0 || in[6] != 0 || in[7] != 0) return CanRecordError::bad_padding;
  f.dlc = in[4];
  // Bytes beyond dlc are ignored (a socket may leave stale data there).
  for (size_t i = 0; i < 8; ++i) f.data[i] = i < f.dlc ? in[8 + i] : 0;
  out = f;
  return CanRecordError::ok;
}

}  // namespace protocols
