#pragma once
// A classic CAN 2.0 frame, independent of any OS. The SocketCAN port converts
// to and from struct can_frame (masking CAN_EFF_FLAG/CAN_RTR_FLAG/CAN_ERR_FLAG
// out of can_id into the flags here); the rig-internal bus carries it as the
// 16-byte record of encode_can_record().
#include <cstddef>
#include <cstdint>

namespace protocols {

struct CanFrame {
  uint32_t id = 0;          // 11-bit (standard) or 29-bit (extended), no flag bits
  bool extended = false;
  bool remote = false;
  uint8_t dlc = 0;          // 0..8
  uint8_t data[8] = {};
};

constexpr uint32_t kCanStdIdMask = 0x7FFu;
constexpr uint32_t kCanExtIdMask = 0x1FFFFFFFu;

constexpr bool is_valid(const CanFrame& f) {
  return f.dlc <= 8 && f.id <= (f.extended ? kCanExtIdMask : kCanStdIdMask);
}

constexpr bool operator==(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.extended != b.extended || a.remote != b.remote || a.dlc != b.dlc)
    return false;
  for (uint8_t i = 0; i < a.dlc && i < 8; ++i)
    if (a.data[i] != b.data[i]) return false;
  return true;
}

}  // namespace protocols
