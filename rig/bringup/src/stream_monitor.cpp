#include "rig/bringup/stream_monitor.hpp"

#include "rig/telemetry_out/telemetry_csv.hpp"

#include <cstdio>

namespace rig::bringup {

namespace {

std::string num(double v, int decimals = 3) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}
std::string num(uint64_t v) { return std::to_string(v); }
std::string num(int64_t v) { return std::to_string(v); }
std::string hex16(uint32_t v) {
  char b[12];
  std::snprintf(b, sizeof b, "0x%04x", v);
  return b;
}

std::string lgmd_flag_names(bool spike, bool collision, bool ffi) {
  std::string s;
  if (spike) s += "spike";
  if (collision) s += std::string(s.empty() ? "" : "|") + "collision";
  if (ffi) s += std::string(s.empty() ? "" : "|") + "ffi";
  return s.empty() ? "-" : s;
}

uint64_t rejected(const protocols::FrameStats& f) {
  return uint64_t{f.bad_length} + f.bad_version + f.unknown_id + f.bad_crc + f.truncated;
}

// The columns of the detector's and the console's records, in the order the
// records carry their fields (telemetry has ground_station.csv's).
const std::vector<std::string>& columns_of(StreamKind k) {
  static const std::vector<std::string> detector = {
      "seq", "capture_time_us", "U", "D", "L", "R", "kappa", "ffi", "flags", "escape", "status",
      "processing_time_us", "uptime_us", "frames_captured", "frames_processed", "frames_dropped",
      "link_tx_dropped"};
  static const std::vector<std::string> console = {"text"};
  switch (k) {
    case StreamKind::detector: return detector;
    case StreamKind::telemetry: break;  // telemetry_out's columns (csv_columns)
    case StreamKind::console: return console;
  }
  return console;
}

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

const char* to_string(StreamKind k) {
  switch (k) {
    case StreamKind::detector: return "detector";
    case StreamKind::telemetry: return "telemetry";
    case StreamKind::console: return "console";
  }
  return "?";
}

std::optional<StreamKind> parse_stream_kind(std::string_view name) {
  if (name == "detector") return StreamKind::detector;
  if (name == "telemetry") return StreamKind::telemetry;
  if (name == "console") return StreamKind::console;
  return std::nullopt;
}

std::string format_line(const Record& r) {
  std::string s = num(r.t_s, 6) + " " + r.message;
  for (const auto& [k, v] : r.fields) s += " " + k + "=" + v;
  return s;
}

StreamMonitor::StreamMonitor(StreamKind kind) : kind_(kind) {}

void StreamMonitor::feed(const uint8_t* data, size_t n, double t_s, std::vector<Record>& out) {
  bytes_ += n;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t b = data[i];
    switch (kind_) {
      case StreamKind::detector:
        take_detector(detector_.push(b), t_s, out);
        for (auto e = detector_.poll(); e != protocols::DetectorLinkDecoder::Event::none; e = detector_.poll())
          take_detector(e, t_s, out);
        break;
      case StreamKind::telemetry:
        if (telemetry_.push(b)) take_telemetry(t_s, out);
        while (telemetry_.poll()) take_telemetry(t_s, out);
        break;
      case StreamKind::console:
        if (b == '\n') {
          end_console_line(t_s, out);
        } else {
          if (!(b == '\t' || b == '\r' || (b >= 0x20 && b < 0x7f))) line_bad_ = true;
          if (line_.size() >= kMaxConsoleLine) {
            line_bad_ = true;
            end_console_line(t_s, out);
          }
          if (b != '\r') line_ += static_cast<char>(b >= 0x20 && b < 0x7f ? b : '?');
        }
        break;
    }
  }
}

void StreamMonitor::finish(double t_s, std::vector<Record>& out) {
  switch (kind_) {
    case StreamKind::detector:
      for (auto e = detector_.poll(); e != protocols::DetectorLinkDecoder::Event::none; e = detector_.poll())
        take_detector(e, t_s, out);
      detector_.abort();
      break;
    case StreamKind::telemetry:
      while (telemetry_.poll()) take_telemetry(t_s, out);
      telemetry_.abort();
      break;
    case StreamKind::console:
      if (!line_.empty() || line_bad_) end_console_line(t_s, out);
      break;
  }
}

void StreamMonitor::end_console_line(double t_s, std::vector<Record>& out) {
  Record r;
  r.t_s = t_s;
  r.message = line_bad_ ? "bad-line" : "line";
  r.fields.emplace_back("text", line_);
  (line_bad_ ? console_bad_ : console_good_) += 1;
  out.push_back(std::move(r));
  line_.clear();
  line_bad_ = false;
}

void StreamMonitor::take_detector(protocols::DetectorLinkDecoder::Event e, double t_s, std::vector<Record>& out) {
  using Event = protocols::DetectorLinkDecoder::Event;
  if (e == Event::none) return;
  Record r;
  r.t_s = t_s;
  if (e == Event::lgmd_result) {
    const auto& x = detector_.lgmd_result();
    r.message = "result";
    r.fields = {{"seq", num(uint64_t{x.seq})},
                {"capture_time_us", num(x.capture_time_us)},
                {"U", num(x.u_potential)},
                {"D", num(x.d_potential)},
                {"L", num(x.l_potential)},
                {"R", num(x.r_potential)},
                {"kappa", num(x.kappa)},
                {"ffi", num(x.ffi)},
                {"flags", lgmd_flag_names(x.spike, x.collision, x.ffi_active)},
                {"escape", protocols::to_string(x.escape)},
                {"status", hex16(x.status)},
                {"processing_time_us", num(uint64_t{x.processing_time_us})}};
  } else {
    const auto& h = detector_.heartbeat();
    r.message = "heartbeat";
    r.fields = {{"uptime_us", num(h.uptime_us)},
                {"status", hex16(h.status)},
                {"frames_captured", num(uint64_t{h.frames_captured})},
                {"frames_processed", num(uint64_t{h.frames_processed})},
                {"frames_dropped", num(uint64_t{h.frames_dropped})},
                {"link_tx_dropped", num(uint64_t{h.link_tx_dropped})}};
  }
  out.push_back(std::move(r));
}

void StreamMonitor::take_telemetry(double t_s, std::vector<Record>& out) {
  const auto& m = telemetry_.message();
  Record r;
  r.t_s = t_s;
  r.telemetry = m;
  using protocols::TelemetryId;
  auto i = [](int64_t v) { return num(v); };
  switch (m.id) {
    case TelemetryId::attitude: {
      const auto& a = m.attitude;
      r.message = "attitude";
      r.fields = {{"time_ms", i(a.time_ms)},          {"roll_cdeg", i(a.roll_cdeg)},
                  {"pitch_cdeg", i(a.pitch_cdeg)},    {"yaw_cdeg", i(a.yaw_cdeg)},
                  {"roll_rate_cdegps", i(a.roll_rate_cdegps)}, {"pitch_rate_cdegps", i(a.pitch_rate_cdegps)},
                  {"yaw_rate_cdegps", i(a.yaw_rate_cdegps)}};
      break;
    }
    case TelemetryId::position: {
      const auto& p = m.position;
      r.message = "position";
      r.fields = {{"time_ms", i(p.time_ms)}, {"x_mm", i(p.x_mm)},       {"y_mm", i(p.y_mm)},
                  {"z_mm", i(p.z_mm)},       {"vx_mmps", i(p.vx_mmps)}, {"vy_mmps", i(p.vy_mmps)},
                  {"vz_mmps", i(p.vz_mmps)}};
      break;
    }
    case TelemetryId::motors: {
      const auto& mo = m.motors;
      r.message = "motors";
      r.fields = {{"time_ms", i(mo.time_ms)},
                  {"motor_us", i(mo.motor_us[0]) + "/" + i(mo.motor_us[1]) + "/" + i(mo.motor_us[2]) + "/" +
                                   i(mo.motor_us[3])},
                  {"throttle_permille", i(mo.throttle_permille)}};
      break;
    }
    case TelemetryId::status: {
      const auto& s = m.status;
      r.message = "status";
      r.fields = {{"time_ms", i(s.time_ms)},
                  {"mode", protocols::to_string(s.mode)},
                  {"armed", s.armed ? "1" : "0"},
                  {"failsafe_flags", hex16(s.failsafe_flags)},
                  {"battery_mv", i(s.battery_mv)},
                  {"loop_time_us", i(s.loop_time_us)}};
      break;
    }
    case TelemetryId::lgmd: {
      const auto& l = m.lgmd;
      r.message = "lgmd";
      r.fields = {{"time_ms", i(l.time_ms)},
                  {"last_command", protocols::to_string(l.last_command)},
                  {"lgmd_flags", hex16(l.lgmd_flags)},
                  {"detector_status", hex16(l.detector_status)},
                  {"U", num(l.u_potential)},
                  {"D", num(l.d_potential)},
                  {"L", num(l.l_potential)},
                  {"R", num(l.r_potential)}};
      break;
    }
    case TelemetryId::faults: {
      const auto& f = m.faults;
      r.message = "faults";
      r.fields = {{"time_ms", i(f.time_ms)},
                  {"link_crc_errors", i(f.link_crc_errors)},
                  {"link_framing_errors", i(f.link_framing_errors)},
                  {"link_timeouts", i(f.link_timeouts)},
                  {"imu_errors", i(f.imu_errors)},
                  {"flow_errors", i(f.flow_errors)},
                  {"ranger_errors", i(f.ranger_errors)},
                  {"radio_tx_failures", i(f.radio_tx_failures)},
                  {"bus_timeouts", i(f.bus_timeouts)},
                  {"control_overruns", i(f.control_overruns)},
                  {"escape_commands", i(f.escape_commands)}};
      break;
    }
    case TelemetryId::escape_decision: {
      const auto& d = m.escape_decision;
      r.message = "escape_decision";
      r.fields = {{"time_ms", i(d.time_ms)},
                  {"decision_index", i(d.decision_index)},
                  {"command", protocols::to_string(d.command)},
                  {"decision", protocols::to_string(d.decision)},
                  {"first_seq", i(d.first_seq)},
                  {"last_seq", i(d.last_seq)},
                  {"capture_time_us", i(d.capture_time_us)},
                  {"results", i(d.results)},
                  {"decided_age_ms", i(d.decided_age_ms)}};
      break;
    }
  }
  out.push_back(std::move(r));
}

StreamCounts StreamMonitor::counts() const {
  StreamCounts c;
  c.bytes = bytes_;
  switch (kind_) {
    case StreamKind::detector: {
      const auto s = detector_.stats();
      c.good = uint64_t{s.lgmd_results} + s.heartbeats;
      c.bad = rejected(s.framing) + s.bad_field;
      c.garbage_bytes = s.framing.garbage_bytes;
      break;
    }
    case StreamKind::telemetry: {
      const auto s = telemetry_.stats();
      c.good = s.messages;
      c.bad = rejected(s.framing) + s.bad_field;
      c.garbage_bytes = s.framing.garbage_bytes;
      break;
    }
    case StreamKind::console:
      c.good = console_good_;
      c.bad = console_bad_;
      break;
  }
  return c;
}

std::vector<std::string> StreamMonitor::csv_columns() const {
  if (kind_ == StreamKind::telemetry) return telemetry_out::telemetry_csv_columns();
  std::vector<std::string> cols = {"t_s", "message"};
  const auto& own = columns_of(kind_);
  cols.insert(cols.end(), own.begin(), own.end());
  return cols;
}

std::string StreamMonitor::csv_header() const {
  // Telemetry as the ground station logs it: the same columns as a trial's
  // ground_station.csv, so one reader takes both.
  if (kind_ == StreamKind::telemetry) return telemetry_out::telemetry_csv_header();
  std::string s;
  for (const auto& c : csv_columns()) s += (s.empty() ? "" : ",") + c;
  return s + "\n";
}

std::string StreamMonitor::csv_row(const Record& r) const {
  if (kind_ == StreamKind::telemetry) return r.telemetry ? telemetry_out::telemetry_csv_row(r.t_s, *r.telemetry) : "";
  std::string s = num(r.t_s, 6) + "," + r.message;
  for (const auto& col : columns_of(kind_)) {
    s += ",";
    for (const auto& [k, v] : r.fields)
      if (k == col) {
        s += csv_quote(v);
        break;
      }
  }
  return s + "\n";
}

}  // namespace rig::bringup
