#include "rig/telemetry_out/mavlink_stream.hpp"

#include <algorithm>

#include "rig/telemetry_out/enu_to_ned.hpp"

namespace rig::telemetry_out {

namespace mav = protocols::mavlink;

mav::Heartbeat heartbeat_of(const protocols::StatusTelemetry& s) {
  mav::Heartbeat h;
  h.custom_mode = static_cast<uint32_t>(s.mode);
  h.base_mode = static_cast<uint8_t>(mav::kModeFlagCustomModeEnabled | (s.armed ? mav::kModeFlagSafetyArmed : 0));
  h.system_status = s.mode == protocols::FlightMode::failsafe ? mav::MavState::critical
                    : s.armed                                 ? mav::MavState::active
                                                              : mav::MavState::standby;
  return h;
}

mav::SysStatus sys_status_of(const protocols::StatusTelemetry& s, const protocols::FaultTelemetry& f) {
  mav::SysStatus st;
  st.load_dpercent = static_cast<uint16_t>(std::min<uint32_t>(1000, uint32_t{s.loop_time_us} * 1000 / kControlCycle_us));
  st.voltage_battery_mv = s.battery_mv;
  st.errors_comm = static_cast<uint16_t>(std::min<uint32_t>(UINT16_MAX, uint32_t{f.link_crc_errors} + f.link_framing_errors));
  return st;
}

std::optional<MavlinkStream> MavlinkStream::open(uint16_t port, std::string& error) {
  auto udp = UdpSender::open(port, error);
  if (!udp) return std::nullopt;
  MavlinkStream s(nullptr);
  s.udp_.emplace(std::move(*udp));
  return s;
}

MavlinkStream::MavlinkStream(FrameSink sink) : sink_(std::move(sink)) {}

template <typename Message>
void MavlinkStream::emit(const Message& msg) {
  uint8_t buf[mav::kMaxFrameBytes];
  const size_t n = encoder_.encode(msg, buf, sizeof buf);
  ++stats_.frames;
  const bool taken = udp_ ? udp_->send(buf, n) : (sink_ && sink_(buf, n));
  if (!taken) ++stats_.dropped;
}

void MavlinkStream::heartbeat(double t_s) {
  emit(heartbeat_of(status_));
  last_heartbeat_s_ = t_s;
}

void MavlinkStream::on_telemetry(double t_s, const protocols::TelemetryMessage& m) {
  using protocols::TelemetryId;
  switch (m.id) {
    case TelemetryId::attitude: emit(to_mavlink(m.attitude)); break;
    case TelemetryId::position: emit(to_mavlink(m.position)); break;
    case TelemetryId::status:
      status_ = m.status;
      heartbeat(t_s);
      emit(sys_status_of(status_, faults_));
      return;
    case TelemetryId::lgmd: {
      const float values[4] = {m.lgmd.u_potential, m.lgmd.d_potential, m.lgmd.l_potential, m.lgmd.r_potential};
      const char* names[4] = {"lgmd_u", "lgmd_d", "lgmd_l", "lgmd_r"};
      for (int i = 0; i < 4; ++i) {
        mav::NamedValueFloat v;
        v.time_boot_ms = m.lgmd.time_ms;
        v.value = values[i];
        mav::set_name(v, names[i]);
        emit(v);
      }
      break;
    }
    case TelemetryId::faults: faults_ = m.faults; break;
    case TelemetryId::motors: break;
    case TelemetryId::escape_decision: {
      // The FC's decision code (protocols::EscapeDecision, 0 = accepted) and
      // the detector seq it refers to, both stamped with the decision's time.
      const auto& d = m.escape_decision;
      const uint32_t decided_ms = d.time_ms - d.decided_age_ms;
      mav::NamedValueFloat code;
      code.time_boot_ms = decided_ms;
      code.value = static_cast<float>(static_cast<uint8_t>(d.decision));
      mav::set_name(code, "escape_dec");
      emit(code);
      mav::NamedValueFloat seq;
      seq.time_boot_ms = decided_ms;
      seq.value = static_cast<float>(d.first_seq);  // exact below 2^24 (155 h at 30 frames/s)
      mav::set_name(seq, "escape_seq");
      emit(seq);
      break;
    }
  }
  if (!last_heartbeat_s_ || t_s - *last_heartbeat_s_ >= kHeartbeatPeriod_s) heartbeat(t_s);
}

}  // namespace rig::telemetry_out
