#include "protocols/mavlink.hpp"

#include <cstring>

#include "protocols/byte_io.hpp"

namespace protocols::mavlink {

using bytes::put_f32;
using bytes::put_i16;
using bytes::put_u16;
using bytes::put_u32;

uint8_t crc_extra(MessageId id) {
  switch (id) {
    case MessageId::heartbeat: return 50;
    case MessageId::sys_status: return 124;
    case MessageId::attitude: return 39;
    case MessageId::local_position_ned: return 185;
    case MessageId::named_value_float: return 170;
  }
  return 0;
}

uint16_t crc_accumulate(uint8_t byte, uint16_t crc) {
  uint8_t tmp = static_cast<uint8_t>(byte ^ static_cast<uint8_t>(crc & 0xFF));
  tmp = static_cast<uint8_t>(tmp ^ static_cast<uint8_t>(tmp << 4));
  return static_cast<uint16_t>((crc >> 8) ^ (static_cast<uint16_t>(tmp) << 8) ^ (static_cast<uint16_t>(tmp) << 3) ^
                               (tmp >> 4));
}

uint16_t crc_x25(const uint8_t* data, size_t n, uint16_t crc) {
  for (size_t i = 0; i < n; ++i) crc = crc_accumulate(data[i], crc);
  return crc;
}

size_t Encoder::frame(MessageId id, const uint8_t* payload, size_t n, uint8_t* out, size_t cap) {
  while (n > 1 && payload[n - 1] == 0) --n;  // v2 payload truncation; the first byte always stays
  const size_t total = kHeaderBytes + n + kChecksumBytes;
  if (cap < total) return 0;
  const uint32_t msgid = static_cast<uint32_t>(id);
  out[0] = kStxV2;
  out[1] = static_cast<uint8_t>(n);
  out[2] = 0;  // incompat_flags: unsigned
  out[3] = 0;  // compat_flags
  out[4] = sequence_;
  out[5] = system_id_;
  out[6] = component_id_;
  out[7] = static_cast<uint8_t>(msgid & 0xFF);
  out[8] = static_cast<uint8_t>((msgid >> 8) & 0xFF);
  out[9] = static_cast<uint8_t>((msgid >> 16) & 0xFF);
  std::memcpy(out + kHeaderBytes, payload, n);
  uint16_t crc = crc_x25(out + 1, kHeaderBytes - 1 + n);
  crc = crc_accumulate(crc_extra(id), crc);
  put_u16(out + kHeaderBytes + n, crc);
  ++sequence_;
  return total;
}

size_t Encoder::encode(const Heartbeat& m, uint8_t* out, size_t cap) {
  uint8_t p[9] = {};
  put_u32(p + 0, m.custom_mode);
  p[4] = m.type;
  p[5] = m.autopilot;
  p[6] = m.base_mode;
  p[7] = static_cast<uint8_t>(m.system_status);
  p[8] = m.mavlink_version;
  return frame(MessageId::heartbeat, p, sizeof p, out, cap);
}

size_t Encoder::encode(const SysStatus& m, uint8_t* out, size_t cap) {
  uint8_t p[31] = {};
  put_u32(p + 0, m.sensors_present);
  put_u32(p + 4, m.sensors_enabled);
  put_u32(p + 8, m.sensors_health);
  put_u16(p + 12, m.load_dpercent);
  put_u16(p + 14, m.voltage_battery_mv);
  put_i16(p + 16, m.current_battery_ca);
  put_u16(p + 18, m.drop_rate_comm_cpercent);
  put_u16(p + 20, m.errors_comm);
  for (int i = 0; i < 4; ++i) put_u16(p + 22 + 2 * i, m.errors_count[i]);
  p[30] = static_cast<uint8_t>(m.battery_remaining_percent);
  return frame(MessageId::sys_status, p, sizeof p, out, cap);
}

size_t Encoder::encode(const Attitude& m, uint8_t* out, size_t cap) {
  uint8_t p[28] = {};
  put_u32(p + 0, m.time_boot_ms);
  put_f32(p + 4, m.roll_rad);
  put_f32(p + 8, m.pitch_rad);
  put_f32(p + 12, m.yaw_rad);
  put_f32(p + 16, m.rollspeed_radps);
  put_f32(p + 20, m.pitchspeed_radps);
  put_f32(p + 24, m.yawspeed_radps);
  return frame(MessageId::attitude, p, sizeof p, out, cap);
}

size_t Encoder::encode(const LocalPositionNed& m, uint8_t* out, size_t cap) {
  uint8_t p[28] = {};
  put_u32(p + 0, m.time_boot_ms);
  put_f32(p + 4, m.x_m);
  put_f32(p + 8, m.y_m);
  put_f32(p + 12, m.z_m);
  put_f32(p + 16, m.vx_mps);
  put_f32(p + 20, m.vy_mps);
  put_f32(p + 24, m.vz_mps);
  return frame(MessageId::local_position_ned, p, sizeof p, out, cap);
}

size_t Encoder::encode(const NamedValueFloat& m, uint8_t* out, size_t cap) {
  uint8_t p[18] = {};
  put_u32(p + 0, m.time_boot_ms);
  put_f32(p + 4, m.value);
  std::memcpy(p + 8, m.name, kNamedValueNameBytes);
  return frame(MessageId::named_value_float, p, sizeof p, out, cap);
}

bool set_name(NamedValueFloat& m, const char* text) {
  const size_t n = std::strlen(text);
  std::memset(m.name, 0, sizeof m.name);
  std::memcpy(m.name, text, n < kNamedValueNameBytes ? n : kNamedValueNameBytes);
  return n <= kNamedValueNameBytes;
}

}  // namespace protocols::mavlink
