#include "fc/telemetry/telemetry_frames.hpp"

namespace fc::telemetry {

using protocols::saturate_i16;
using protocols::saturate_i32;
using protocols::saturate_u16;

namespace {
constexpr float kCdegPerRad = 18000.0f / 3.14159265f;
}

size_t TelemetryCycle::next(const Snapshot& s, uint8_t* out, size_t cap) {
  if (index_ == kEscapeDecisionSlot && !s.have_escape_decision) index_ = 0;  // nothing decided yet
  const uint8_t which = index_;
  index_ = static_cast<uint8_t>((index_ + 1) % kMessages);
  const auto& e = s.estimate;
  switch (which) {
    case 0: {
      protocols::AttitudeTelemetry m;
      m.time_ms = s.time_ms;
      m.roll_cdeg = saturate_i16(e.attitude.roll() * kCdegPerRad);
      m.pitch_cdeg = saturate_i16(e.attitude.pitch() * kCdegPerRad);
      m.yaw_cdeg = saturate_i16(e.attitude.yaw() * kCdegPerRad);
      m.roll_rate_cdegps = saturate_i16(e.rate_radps.x * kCdegPerRad);
      m.pitch_rate_cdegps = saturate_i16(e.rate_radps.y * kCdegPerRad);
      m.yaw_rate_cdegps = saturate_i16(e.rate_radps.z * kCdegPerRad);
      return protocols::encode_telemetry(m, out, cap);
    }
    case 1: {
      protocols::PositionTelemetry m;
      m.time_ms = s.time_ms;
      m.x_mm = saturate_i32(e.position_m.x * 1000.0f);
      m.y_mm = saturate_i32(e.position_m.y * 1000.0f);
      m.z_mm = saturate_i32(e.position_m.z * 1000.0f);
      m.vx_mmps = saturate_i16(e.velocity_mps.x * 1000.0f);
      m.vy_mmps = saturate_i16(e.velocity_mps.y * 1000.0f);
      m.vz_mmps = saturate_i16(e.velocity_mps.z * 1000.0f);
      return protocols::encode_telemetry(m, out, cap);
    }
    case 2: {
      protocols::MotorTelemetry m;
      m.time_ms = s.time_ms;
      for (int i = 0; i < 4; ++i) m.motor_us[i] = s.motors.pulse_us[i];
      m.throttle_permille = saturate_u16(static_cast<uint32_t>(s.thrust_fraction * 1000.0f + 0.5f));
      return protocols::encode_telemetry(m, out, cap);
    }
    case 3: {
      protocols::StatusTelemetry m;
      m.time_ms = s.time_ms;
      m.mode = s.mode;
      m.armed = s.armed;
      m.failsafe_flags = s.failsafe_flags;
      m.battery_mv = 0;  // no battery monitor is modelled (ADC not in the HAL)
      m.loop_time_us = s.loop_time_us;
      return protocols::encode_telemetry(m, out, cap);
    }
    case 4: {
      protocols::LgmdTelemetry m;
      m.time_ms = s.time_ms;
      m.last_command = s.last_command;
      m.lgmd_flags = s.lgmd_flags;
      m.detector_status = s.detector_status;
      m.u_potential = s.potentials[0];
      m.d_potential = s.potentials[1];
      m.l_potential = s.potentials[2];
      m.r_potential = s.potentials[3];
      return protocols::encode_telemetry(m, out, cap);
    }
    case kEscapeDecisionSlot: {
      protocols::EscapeDecisionTelemetry m = s.escape_decision;
      m.time_ms = s.time_ms;
      return protocols::encode_telemetry(m, out, cap);
    }
    default: {
      protocols::FaultTelemetry m;
      m.time_ms = s.time_ms;
      m.link_crc_errors = saturate_u16(s.link_crc_errors);
      m.link_framing_errors = saturate_u16(s.link_framing_errors);
      m.link_timeouts = saturate_u16(s.link_timeouts);
      m.imu_errors = saturate_u16(s.imu_errors);
      m.flow_errors = saturate_u16(s.flow_errors);
      m.ranger_errors = saturate_u16(s.ranger_errors);
      m.radio_tx_failures = saturate_u16(s.radio_tx_failures);
      m.bus_timeouts = saturate_u16(s.bus_timeouts);
      m.control_overruns = saturate_u16(s.control_overruns);
      m.escape_commands = saturate_u16(s.escape_commands);
      return protocols::encode_telemetry(m, out, cap);
    }
  }
}

}  // namespace fc::telemetry
