#pragma once
// CanFrame <-> the 32-bit can_id of Linux's struct can_frame, as pure integer
// code (no linux headers, so it builds for the board and is unit-tested
// anywhere). The host SocketCAN port static_asserts these against
// <linux/can.h>: CAN_EFF_FLAG 0x80000000U, CAN_RTR_FLAG 0x40000000U,
// CAN_ERR_FLAG 0x20000000U, CAN_SFF_MASK 0x000007FFU, CAN_EFF_MASK
// 0x1FFFFFFFU, CAN_MAX_DLEN 8.
#include <cstdint>

#include "protocols/can_frame.hpp"

namespace protocols {

constexpr uint32_t kLinuxCanEffFlag = 0x80000000u;  // CAN_EFF_FLAG: 29-bit id
constexpr uint32_t kLinuxCanRtrFlag = 0x40000000u;  // CAN_RTR_FLAG: remote request
constexpr uint32_t kLinuxCanErrFlag = 0x20000000u;  // CAN_ERR_FLAG: error message frame
constexpr uint32_t kLinuxCanSffMask = 0x000007FFu;  // CAN_SFF_MASK
constexpr uint32_t kLinuxCanEffMask = 0x1FFFFFFFu;  // CAN_EFF_MASK
constexpr uint8_t kLinuxCanMaxDlen = 8;             // CAN_MAX_DLEN
static_assert(kLinuxCanSffMask == kCanStdIdMask && kLinuxCanEffMask == kCanExtIdMask);

// The can_id for f (id masked to its width, EFF/RTR set from the flags).
constexpr uint32_t to_socketcan_id(const CanFrame& f) {
  uint32_t id = f.extended ? ((f.id & kLinuxCanEffMask) | kLinuxCanEffFlag) : (f.id & kLinuxCanSffMask);
  if (f.remote) id |= kLinuxCanRtrFlag;
  return id;
}

enum class SocketCanIdResult : uint8_t {
  ok = 0,
  error_frame,     // CAN_ERR_FLAG set: a controller error report, not data
  bad_std_id,      // no EFF flag but bits above the 11-bit id set
};

// Splits can_id into out.id / extended / remote (dlc and data untouched).
// A standard id with bits 11..28 set is rejected rather than silently masked.
constexpr SocketCanIdResult from_socketcan_id(uint32_t can_id, CanFrame& out) {
  if (can_id & kLinuxCanErrFlag) return SocketCanIdResult::error_frame;
  const bool extended = (can_id & kLinuxCanEffFlag) != 0;
  const uint32_t id = can_id & kLinuxCanEffMask;
  if (!extended && id > kLinuxCanSffMask) return SocketCanIdResult::bad_std_id;
  out.id = id;
  out.extended = extended;
  out.remote = (can_id & kLinuxCanRtrFlag) != 0;
  return SocketCanIdResult::ok;
}

}  // namespace protocols
