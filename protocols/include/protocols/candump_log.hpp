#pragma once
// One CAN frame as a line of `candump -L` (can-utils' log format, which
// canplayer replays):   (1700000000.123456) vcan0 123#DEADBEEF
//   standard ids: 3 hex digits; extended: 8 hex digits; data: 2 upper-case
//   hex digits per byte; remote frames: `123#R`, with the dlc appended when
//   it is not 0 (`123#R4`), as can-utils' lib.c prints them.
// Pure formatting into caller buffers (no heap, no locale, no printf).
#include <cstddef>
#include <cstdint>

#include "protocols/can_frame.hpp"

namespace protocols {

constexpr size_t kCandumpMaxIfaceBytes = 15;  // IFNAMSIZ - 1
// "(" 20-digit seconds "." 6 digits ") " iface " " 8 digits "#" 16 digits + NUL
constexpr size_t kCandumpMaxLineBytes = 1 + 20 + 1 + 6 + 2 + kCandumpMaxIfaceBytes + 1 + 8 + 1 + 16 + 1;

// Writes the line without a newline, NUL-terminated; returns its length
// (excluding the NUL), or 0 when cap is too small, iface is empty / longer
// than 15 characters / not printable ASCII without spaces, or f is not valid.
size_t format_candump_line(const CanFrame& f, uint64_t time_us, const char* iface, char* out,
                           size_t cap);

struct CandumpRecord {
  uint64_t time_us = 0;
  char iface[kCandumpMaxIfaceBytes + 1] = {};
  CanFrame frame{};
};

enum class CandumpError : uint8_t {
  ok = 0,
  bad_timestamp,    // not "(seconds.micro)" with 1..20 digits and exactly 6 decimals
  bad_iface,        // missing, longer than 15 characters, or not printable ASCII
  bad_id,           // not 3 or 8 hex digits, or an extended id above 0x1FFFFFFF
  error_frame,      // 8-digit id with CAN_ERR_FLAG (candump logs controller errors so)
  fd_frame,         // "##": CAN FD, which CanFrame does not carry
  bad_data,         // odd number of hex digits, non-hex character, more than 8 bytes
  bad_remote_dlc,   // "R" followed by something other than one digit 0..8
  trailing,         // characters after the frame other than a newline / CR
};
const char* to_string(CandumpError e);

struct CandumpParse {
  CandumpError error = CandumpError::ok;
  size_t offset = 0;  // byte offset in the line where parsing stopped
};

// Parses one line (n bytes, no NUL needed; a trailing "\n" or "\r\n" is
// allowed). On error, out is unchanged and offset names the bad byte.
CandumpParse parse_candump_line(const char* line, size_t n, CandumpRecord& out);

}  // namespace protocols
