#include "rig/telemetry_out/telemetry_csv.hpp"

#include <cstdio>
#include <cstdlib>

namespace rig::telemetry_out {

namespace {

using protocols::TelemetryId;

const char* kind_of(TelemetryId id) {
  switch (id) {
    case TelemetryId::attitude: return "attitude";
    case TelemetryId::position: return "position";
    case TelemetryId::motors: return "motors";
    case TelemetryId::status: return "status";
    case TelemetryId::lgmd: return "lgmd";
    case TelemetryId::faults: return "faults";
    case TelemetryId::escape_decision: return "escape_decision";
  }
  return "?";
}

std::string n(long long v) { return std::to_string(v); }
std::string f32(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", static_cast<double>(v));
  return b;
}

// The message's time_ms and its other fields, in its group's order.
std::vector<std::string> values_of(const protocols::TelemetryMessage& m, uint32_t& time_ms) {
  switch (m.id) {
    case TelemetryId::attitude: {
      const auto& a = m.attitude;
      time_ms = a.time_ms;
      return {n(a.roll_cdeg), n(a.pitch_cdeg), n(a.yaw_cdeg), n(a.roll_rate_cdegps), n(a.pitch_rate_cdegps),
              n(a.yaw_rate_cdegps)};
    }
    case TelemetryId::position: {
      const auto& p = m.position;
      time_ms = p.time_ms;
      return {n(p.x_mm), n(p.y_mm), n(p.z_mm), n(p.vx_mmps), n(p.vy_mmps), n(p.vz_mmps)};
    }
    case TelemetryId::motors: {
      const auto& o = m.motors;
      time_ms = o.time_ms;
      return {n(o.motor_us[0]), n(o.motor_us[1]), n(o.motor_us[2]), n(o.motor_us[3]), n(o.throttle_permille)};
    }
    case TelemetryId::status: {
      const auto& s = m.status;
      time_ms = s.time_ms;
      return {protocols::to_string(s.mode), n(s.armed ? 1 : 0), n(s.failsafe_flags), n(s.battery_mv),
              n(s.loop_time_us)};
    }
    case TelemetryId::lgmd: {
      const auto& l = m.lgmd;
      time_ms = l.time_ms;
      return {protocols::to_string(l.last_command), n(l.lgmd_flags), n(l.detector_status), f32(l.u_potential),
              f32(l.d_potential), f32(l.l_potential), f32(l.r_potential)};
    }
    case TelemetryId::faults: {
      const auto& x = m.faults;
      time_ms = x.time_ms;
      return {n(x.link_crc_errors), n(x.link_framing_errors), n(x.link_timeouts), n(x.imu_errors),
              n(x.flow_errors), n(x.ranger_errors), n(x.radio_tx_failures), n(x.bus_timeouts),
              n(x.control_overruns), n(x.escape_commands)};
    }
    case TelemetryId::escape_decision: {
      const auto& x = m.escape_decision;
      time_ms = x.time_ms;
      return {n(x.decision_index), protocols::to_string(x.command), protocols::to_string(x.decision),
              n(x.first_seq), n(x.last_seq), n(x.capture_time_us), n(x.results), n(x.decided_age_ms)};
    }
  }
  return {};
}

// t_s, kind, time_ms (empty when not known), then `values` in the columns
// of `kind`'s group and nothing in the others.
std::string row(double t_s, const char* kind, const std::string& time_ms, const std::vector<std::string>& values) {
  char t[32];
  std::snprintf(t, sizeof t, "%.6f", t_s);
  std::string s = std::string(t) + "," + kind + "," + time_ms;
  bool found = false;
  for (const auto& g : telemetry_csv_groups()) {
    const bool mine = std::string(g.kind) == kind;
    if (mine && values.size() != g.fields.size()) std::abort();  // the table above and values_of disagree
    found = found || mine;
    for (size_t i = 0; i < g.fields.size(); ++i) s += "," + (mine ? values[i] : std::string());
  }
  if (!found) std::abort();
  return s + "\n";
}

}  // namespace

const std::vector<TelemetryCsvGroup>& telemetry_csv_groups() {
  static const std::vector<TelemetryCsvGroup> groups = {
      {"attitude",
       {"roll_cdeg", "pitch_cdeg", "yaw_cdeg", "roll_rate_cdegps", "pitch_rate_cdegps", "yaw_rate_cdegps"}},
      {"position", {"x_mm", "y_mm", "z_mm", "vx_mmps", "vy_mmps", "vz_mmps"}},
      {"motors", {"motor1_us", "motor2_us", "motor3_us", "motor4_us", "throttle_permille"}},
      {"status", {"mode", "armed", "failsafe_flags", "battery_mv", "loop_time_us"}},
      {"lgmd",
       {"last_command", "lgmd_flags", "detector_status", "u_potential", "d_potential", "l_potential",
        "r_potential"}},
      {"faults",
       {"link_crc_errors", "link_framing_errors", "link_timeouts", "imu_errors", "flow_errors", "ranger_errors",
        "radio_tx_failures", "bus_timeouts", "control_overruns", "escape_commands"}},
      {"escape_decision",
       {"decision_index", "command", "decision", "first_seq", "last_seq", "capture_time_us", "results",
        "decided_age_ms"}},
      {"undecodable", {"payload_bytes"}},
  };
  return groups;
}

std::vector<std::string> telemetry_csv_columns() {
  std::vector<std::string> c = {"t_s", "kind", "time_ms"};
  for (const auto& g : telemetry_csv_groups())
    for (const char* f : g.fields) c.emplace_back(f);
  return c;
}

std::string telemetry_csv_header() {
  std::string s;
  for (const auto& c : telemetry_csv_columns()) s += (s.empty() ? "" : ",") + c;
  return s + "\n";
}

std::string telemetry_csv_row(double t_s, const protocols::TelemetryMessage& m) {
  uint32_t time_ms = 0;
  const auto values = values_of(m, time_ms);
  return row(t_s, kind_of(m.id), std::to_string(time_ms), values);
}

std::string telemetry_csv_undecodable_row(double t_s, size_t payload_bytes) {
  return row(t_s, "undecodable", "", {std::to_string(payload_bytes)});
}

}  // namespace rig::telemetry_out
