#pragma once
// The rig-internal bus's 16-byte record of a CAN frame: the same bytes as
// Linux's struct can_frame on a little-endian machine, so a record can be
// written to a CAN_RAW socket unchanged and a socket's frames logged as
// records.
//   0..3   can_id, little-endian, with EFF/RTR flags (socketcan_id.hpp)
//   4      dlc (0..8)
//   5..7   0 (struct can_frame's __pad, __res0, len8_dlc)
//   8..15  data; bytes beyond dlc are 0
#include <cstddef>
#include <cstdint>

#include "protocols/can_frame.hpp"

namespace protocols {

constexpr size_t kCanRecordBytes = 16;

enum class CanRecordError : uint8_t {
  ok = 0,
  short_buffer,   // fewer than 16 bytes
  error_frame,    // CAN_ERR_FLAG set
  bad_std_id,     // standard id above 0x7FF
  bad_dlc,        // dlc > 8
  bad_padding,    // bytes 5..7 not zero
};
const char* to_string(CanRecordError e);

// Writes 16 bytes; returns 16, or 0 when cap < 16 or f is not valid.
size_t encode_can_record(const CanFrame& f, uint8_t* out, size_t cap);
CanRecordError decode_can_record(const uint8_t* in, size_t n, CanFrame& out);

}  // namespace protocols
