#pragma once
// Motor outputs on CAN: how a firmware that is not in lockstep (the host
// port free-running with --pwm=canM, and the HIL FC image to come) tells
// the rig each ESC pulse-width change. In lockstep the changes travel in
// Done with their simulated times instead; a free-running firmware's clock
// is its own, so the rig takes the arrival time as the change's time.
//
// One frame per change, 29-bit extended id on byte boundaries like the
// sensor bus (sensor_bus.hpp) so candump reads it directly as KK NN 00 CC:
//   bits 28..24  KK  0x03 (motor output; the sensor bus uses 0x01 and 0x02)
//   bits 23..16  NN  node id of the firmware (0x01 flight controller)
//   bits 15..8   00  reserved
//   bits  7..0   CC  PWM channel (0..7)
// Data (dlc 6): pulse_us u16 little-endian, then the firmware's own clock at
// the change, time_ms u32 little-endian (for logs; the rig does not time by it).
#include <cstdint>

#include "protocols/can_frame.hpp"

namespace protocols {

constexpr uint8_t kMotorOutputKind = 0x03;
constexpr uint8_t kMotorOutputMaxChannel = 7;
constexpr uint8_t kMotorOutputDlc = 6;

struct MotorOutput {
  uint8_t node = 0;
  uint8_t channel = 0;
  uint16_t pulse_us = 0;
  uint32_t time_ms = 0;
};

constexpr CanFrame encode_motor_output(const MotorOutput& m) {
  CanFrame f;
  f.id = (uint32_t{kMotorOutputKind} << 24) | (uint32_t{m.node} << 16) | m.channel;
  f.extended = true;
  f.dlc = kMotorOutputDlc;
  f.data[0] = static_cast<uint8_t>(m.pulse_us);
  f.data[1] = static_cast<uint8_t>(m.pulse_us >> 8);
  for (int i = 0; i < 4; ++i) f.data[2 + i] = static_cast<uint8_t>(m.time_ms >> (8 * i));
  return f;
}

// False for any frame that is not a well-formed motor output (another kind,
// a reserved bit set, a channel past 7, the wrong length, a remote frame).
constexpr bool parse_motor_output(const CanFrame& f, MotorOutput& out) {
  if (!f.extended || f.remote || f.dlc != kMotorOutputDlc) return false;
  if ((f.id >> 24) != kMotorOutputKind || ((f.id >> 8) & 0xFFu) != 0) return false;
  const uint8_t channel = static_cast<uint8_t>(f.id & 0xFFu);
  if (channel > kMotorOutputMaxChannel) return false;
  out.node = static_cast<uint8_t>((f.id >> 16) & 0xFFu);
  out.channel = channel;
  out.pulse_us = static_cast<uint16_t>(f.data[0] | (f.data[1] << 8));
  out.time_ms = 0;
  for (int i = 0; i < 4; ++i) out.time_ms |= uint32_t{f.data[2 + i]} << (8 * i);
  return true;
}

}  // namespace protocols
