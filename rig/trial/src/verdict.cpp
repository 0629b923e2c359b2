#include "rig/trial/verdict.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "rig/json/json_writer.hpp"

namespace rig::trial {

namespace {

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

bool failsafe_like(protocols::FlightMode m) {
  return m == protocols::FlightMode::failsafe || m == protocols::FlightMode::land;
}

// "ignored_not_flying 1, ignored_refractory 2": each reason the FC reported,
// in the order they first appear, with how many escapes got it.
std::string decision_tally(const std::vector<EscapeEvent>& escapes) {
  std::vector<std::pair<std::string, int>> tally;
  for (const auto& e : escapes) {
    if (!e.reported) continue;  // counted apart: see judge()
    const std::string why = fc_decision_text(e);
    auto it = std::find_if(tally.begin(), tally.end(), [&](const auto& t) { return t.first == why; });
    if (it == tally.end()) tally.emplace_back(why, 1);
    else ++it->second;
  }
  std::string out;
  for (const auto& [why, n] : tally) out += (out.empty() ? "" : ", ") + why + " " + std::to_string(n);
  return out;
}

}  // namespace

double first_process_fault_s(const TrialOutcome& o) {
  double first = -1;
  for (const auto& r : o.process_faults)
    if (r.applied_s >= 0 && (first < 0 || r.applied_s < first)) first = r.applied_s;
  return first;
}

double first_fault_s(const TrialOutcome& o) {
  const double process_s = first_process_fault_s(o);
  if (o.bus_outage_s < 0) return process_s;
  return process_s < 0 ? o.bus_outage_s : std::min(process_s, o.bus_outage_s);
}

double failsafe_after_fault_s(const TrialOutcome& o) {
  const double fault_s = first_fault_s(o);
  if (fault_s < 0) return -1;
  // The mode in force at the fault (the last report before it), then every change after it.
  for (size_t i = 0; i < o.fc_modes.size(); ++i) {
    const auto& c = o.fc_modes[i];
    const bool in_force_at_fault = c.t_s <= fault_s && (i + 1 == o.fc_modes.size() || o.fc_modes[i + 1].t_s > fault_s);
    if (in_force_at_fault && failsafe_like(c.mode)) return 0.0;
    if (c.t_s > fault_s && failsafe_like(c.mode)) return c.t_s - fault_s;
  }
  return -1;
}

bool ParamUploadRecord::accepted() const {
  if (!requested) return true;
  if (uploads.empty()) return false;
  for (const auto& u : uploads)
    if (u.gave_up || (u.acked && !u.accepted(sent_crc))) return false;
  return true;
}

std::string ParamUploadRecord::failure() const {
  if (accepted()) return "";
  for (const auto& u : uploads) {
    const std::string what = "lgmd.params (" + source + "), set seq " + std::to_string(u.seq) +
                             (u.reason == "start" ? std::string() : " (sent after a " + u.reason + ")");
    if (u.gave_up)
      return what + ": the detector never acknowledged it (" + std::to_string(u.attempts) + " sends, " +
             std::to_string(retry_ms) + " ms apart)";
    if (!u.acked || u.accepted(sent_crc)) continue;
    if (u.ack.result != protocols::ParamAckResult::accepted)
      return what + ": the detector rejected it: " + protocols::to_string(u.ack.result) + ", field " + u.field +
             " (it flies its set seq " + std::to_string(u.ack.applied_seq) + ")";
    char crcs[64];
    std::snprintf(crcs, sizeof crcs, "0x%04X, sent 0x%04X", u.ack.params_crc, sent_crc);
    return what + ": the detector acknowledged other parameters (CRC " + crcs + ", its set seq " +
           std::to_string(u.ack.applied_seq) + ")";
  }
  return "lgmd.params (" + source + "): no upload was made";
}

Verdict judge(const scenario::PassCriteria& pass, const TrialOutcome& o) {
  Verdict v;
  auto fail = [&](std::string why) { v.reasons.push_back(std::move(why)); };

  // A wall-clock trial whose world fell behind did not fly in real time:
  // nothing about its flight is judged.
  if (!o.realtime.fell_behind.empty()) {
    fail("fell behind the wall clock: " + o.realtime.fell_behind + "; the flight is not judged");
    return v;
  }
  if (!o.firmware_failure.empty()) fail("firmware failure: " + o.firmware_failure);
  if (o.interrupted_by_signal != 0)
    fail(std::string("interrupted by ") + signal_name(o.interrupted_by_signal) + " at t=" + fixed(o.sim_time_s, 3) +
         " s: the flight did not finish");
  else if (!o.completed)
    fail("trial stopped at t=" + fixed(o.sim_time_s, 3) + " s before its end");

  const bool collided = !o.collisions.empty();
  switch (pass.collision) {
    case scenario::CollisionRule::forbidden:
      if (collided)
        fail("collided with " + o.collisions.front().with + " at t=" +
             fixed(o.collisions.front().t_s, 3) + " s");
      break;
    case scenario::CollisionRule::required:
      if (!collided) fail("a collision was required (control run) but none happened");
      break;
    case scenario::CollisionRule::ignored: break;
  }
  if (pass.min_clearance_m > 0 && o.min_clearance_m < pass.min_clearance_m)
    fail("clearance " + fixed(o.min_clearance_m, 3) + " m to " + o.min_clearance_to +
         " is below " + fixed(pass.min_clearance_m, 3) + " m");
  // Acted on means the FC reported it flew the command (EscapeEvent). A
  // command the FC never reported on is unknown: it cannot count as acted on,
  // and the reason says so rather than blame the FC.
  const bool any_acted =
      std::any_of(o.escapes.begin(), o.escapes.end(), [](const EscapeEvent& e) { return e.acted; });
  const auto unknown = static_cast<size_t>(
      std::count_if(o.escapes.begin(), o.escapes.end(), [](const EscapeEvent& e) { return !e.reported; }));
  if (pass.escape_required && !any_acted) {
    if (o.escapes.empty())
      fail("no escape command was issued");
    else if (unknown > 0)
      fail("the FC acted on none of the detector's escape commands it reported on (" +
           (unknown < o.escapes.size() ? decision_tally(o.escapes) + "; " : std::string()) +
           std::to_string(unknown) + " of " + std::to_string(o.escapes.size()) + " unknown: no report received)");
    else
      fail("the FC acted on none of the detector's escape commands (" + decision_tally(o.escapes) + ")");
  }
  if (!pass.escape_allowed.empty()) {
    for (const auto& e : o.escapes) {
      if (!e.acted) continue;  // ignored by the FC (its reported reason), or unknown
      if (std::find(pass.escape_allowed.begin(), pass.escape_allowed.end(), e.command) ==
          pass.escape_allowed.end()) {
        fail(std::string("escape '") + protocols::to_string(e.command) + "' at t=" + fixed(e.t_s, 3) +
             " s goes toward the threat");
      }
    }
  }
  const double fault_s = first_fault_s(o);
  const bool bus_first = o.bus_outage_s >= 0 && fault_s == o.bus_outage_s && first_process_fault_s(o) != fault_s;
  const std::string at_fault =
      std::string(bus_first ? "the sensor-bus outage" : "the process fault") + " at t=" + fixed(fault_s, 3) + " s";
  if (pass.failsafe_within_s) {
    const double after = failsafe_after_fault_s(o);
    if (fault_s < 0)
      fail("pass.failsafe_within_s: no process fault struck (nor a sensor-bus outage) to judge it against");
    else if (after < 0)
      fail("the FC reported neither failsafe nor land after " + at_fault + " (pass.failsafe_within_s " +
           fixed(*pass.failsafe_within_s, 3) + " s)");
    else if (after > *pass.failsafe_within_s)
      fail("the FC reported failsafe/land " + fixed(after, 3) + " s after " + at_fault + ", later than " +
           fixed(*pass.failsafe_within_s, 3) + " s (pass.failsafe_within_s)");
  }
  if (pass.mode_after_fault) {
    const std::string want = protocols::to_string(*pass.mode_after_fault);
    if (fault_s < 0)
      fail("pass.mode_after_fault: no process fault struck (nor a sensor-bus outage) to judge it against");
    else if (o.last_fc_status_t_s <= fault_s || o.fc_modes.empty())
      fail("no FC status telemetry after " + at_fault + ": its mode (pass.mode_after_fault " + want +
           ") cannot be judged");
    else if (o.fc_modes.back().mode != *pass.mode_after_fault)
      fail(std::string("the FC's mode after ") + at_fault + " was " + protocols::to_string(o.fc_modes.back().mode) +
           " (its last status report, t=" + fixed(o.last_fc_status_t_s, 3) + " s), not " + want +
           " (pass.mode_after_fault)");
  }
  if (const std::string why = o.lgmd_params.failure(); !why.empty()) fail(why);
  v.passed = v.reasons.empty();
  return v;
}

std::string verdict_json(const Verdict& v, const TrialOutcome& o) {
  using namespace rig::json;
  Array collisions;
  for (const auto& c : o.collisions)
    collisions.add(Object().add("t_s", number(c.t_s, 4)).add("with", string(c.with)).value());
  Array escapes;
  for (const auto& e : o.escapes)
    escapes.add(Object()
                    .add("t_s", number(e.t_s, 4))
                    .add("command", string(protocols::to_string(e.command)))
                    .add("detector_seq", unsigned_integer(e.detector_seq))
                    .add("acted", e.reported ? boolean(e.acted) : null())
                    .add("fc_decision", string(fc_decision_text(e)))
                    .add("fc_decided_ms", e.reported ? unsigned_integer(e.fc_decided_ms) : null())
                    .value());
  Object counters;
  for (const auto& [name, count] : o.counters) counters.add(name, unsigned_integer(count));
  Array firmwares;
  for (const auto& f : o.firmwares) {
    Object fw;
    fw.add("name", string(f.name)).add("kind", string(f.kind)).add("image", string(f.image));
    if (!f.image_sha256.empty()) fw.add("sha256", string(f.image_sha256));
    if (f.has_compute_cycles)
      fw.add("lgmd_compute_cycles", Object()
                                        .add("frames", unsigned_integer(f.frames_processed))
                                        .add("mean_per_frame", number(f.compute_cycles_mean, 1))
                                        .add("max_per_frame", unsigned_integer(f.compute_cycles_max))
                                        .value());
    if (f.has_emulation) {
      fw.add("emulation", Object()
                              .add("powered_s", number(f.powered_s, 6))
                              .add("instructions", unsigned_integer(f.instructions))
                              .add("cycles", unsigned_integer(f.cycles))
                              .add("sleep_cycles", unsigned_integer(f.sleep_cycles))
                              .add("poll_skipped_cycles", unsigned_integer(f.poll_skipped_cycles))
                              .add("instructions_per_sim_s", number(f.per_powered_s(f.instructions), 0))
                              .add("cycles_per_sim_s", number(f.per_powered_s(f.cycles), 0))
                              .add("awake_fraction", number(f.awake_fraction(), 4))
                              .add("core_hz", unsigned_integer(f.core_hz))
                              .add("stack_high_water_bytes", unsigned_integer(f.stack_high_water_bytes))
                              .add("stack_bytes", unsigned_integer(f.stack_bytes))
                              .value());
    }
    firmwares.add(fw.value());
  }
  Array reasons;
  for (const auto& r : v.reasons) reasons.add(string(r));
  Array not_applied;
  for (const auto& f : o.faults_not_applied) not_applied.add(string(f));
  Array process_faults;
  for (const auto& r : o.process_faults)
    process_faults.add(Object()
                           .add("firmware", string(r.firmware))
                           .add("fault", string(r.fault))
                           .add("at_s", number(r.at_s, 4))
                           .add("applied_s", r.applied_s >= 0 ? number(r.applied_s, 4) : null())
                           .add("restarted_s", r.restarted_s >= 0 ? number(r.restarted_s, 4) : null())
                           .add("what", string(r.what))
                           .value());
  Array modes;
  for (const auto& m : o.fc_modes)
    modes.add(Object().add("t_s", number(m.t_s, 4)).add("mode", string(protocols::to_string(m.mode))).value());
  const double failsafe_after = failsafe_after_fault_s(o);
  // The parameters the detector acknowledged (null when the scenario sent none).
  Value lgmd_params = null();
  if (o.lgmd_params.requested) {
    const ParamUploadRecord& p = o.lgmd_params;
    Object values;
    for (const auto& [name, text] : p.parameters) values.add(name, string(text));
    char crc[8];
    std::snprintf(crc, sizeof crc, "0x%04X", p.sent_crc);
    auto time_or_null = [](double t_s) { return t_s >= 0 ? number(t_s, 4) : null(); };
    Array uploads;
    for (const auto& u : p.uploads) {
      char acked_crc[8];
      std::snprintf(acked_crc, sizeof acked_crc, "0x%04X", u.ack.params_crc);
      uploads.add(Object()
                      .add("reason", string(u.reason))
                      .add("seq", unsigned_integer(u.seq))
                      .add("reboot_seen_t_s", time_or_null(u.reboot_seen_t_s))
                      .add("detector_boot_t_s", time_or_null(u.detector_boot_t_s))
                      .add("sent_t_s", time_or_null(u.first_sent_t_s))
                      .add("sends", unsigned_integer(u.attempts))
                      .add("acked", boolean(u.acked))
                      .add("acked_t_s", u.acked ? number(u.acked_t_s, 4) : null())
                      .add("result", u.acked ? string(protocols::to_string(u.ack.result)) : null())
                      .add("field", u.acked ? string(u.field) : null())
                      .add("acked_crc", u.acked ? string(acked_crc) : null())
                      .add("applied_seq", u.acked ? unsigned_integer(u.ack.applied_seq) : null())
                      .add("accepted", boolean(u.accepted(p.sent_crc)))
                      .add("without_set_s", time_or_null(u.without_set_s()))
                      .value());
    }
    Object rec;
    rec.add("source", string(p.source))
        .add("crc", string(crc))
        .add("retry_ms", unsigned_integer(p.retry_ms))
        .add("accepted", boolean(p.accepted()))
        .add("uploads", uploads.value())
        .add("parameters", values.value());
    lgmd_params = rec.value();
  }
  // --realtime: how the world kept to the wall clock (wall-clock facts, unlike the rest).
  Value realtime = null();
  if (o.realtime.on) {
    const RealtimeRecord& r = o.realtime;
    realtime = Object()
                   .add("max_behind_ms", number(static_cast<double>(r.max_behind_us) * 1e-3, 3))
                   .add("world_steps", unsigned_integer(r.steps))
                   .add("late_steps", unsigned_integer(r.late_steps))
                   .add("worst_late_ms", number(static_cast<double>(r.worst_late_us) * 1e-3, 3))
                   .add("total_late_ms", number(static_cast<double>(r.total_late_us) * 1e-3, 3))
                   .add("fell_behind", r.fell_behind.empty() ? null() : string(r.fell_behind))
                   .value();
  }
  // min_clearance_m is infinite when there was nothing to keep clear of (no
  // obstacle, no intruder): null then, as for every non-finite number.
  return Object()
      .add("result", string(v.passed ? "pass" : "fail"))
      .add("scenario", string(o.scenario))
      .add("seed", unsigned_integer(o.seed))
      .add("collided", boolean(!o.collisions.empty()))
      .add("collisions", collisions.value())
      .add("min_clearance_m", number(o.min_clearance_m, 4))
      .add("min_clearance_to", string(o.min_clearance_to))
      .add("min_clearance_t_s", number(o.min_clearance_t_s, 4))
      .add("escapes", escapes.value())
      .add("firmwares", firmwares.value())
      .add("firmware_failure", string(o.firmware_failure))
      .add("completed", boolean(o.completed))
      .add("interrupted_by", o.interrupted_by_signal != 0 ? string(signal_name(o.interrupted_by_signal)) : null())
      .add("sim_time_s", number(o.sim_time_s, 4))
      .add("wall_time_s", number(o.wall_time_s, 3))
      .add("real_time_factor", number(o.wall_time_s > 0 ? o.sim_time_s / o.wall_time_s : 0.0, 2))
      .add("clock", string(o.realtime.on ? "realtime" : "lockstep"))
      .add("deterministic", boolean(!o.realtime.on))
      .add("realtime", realtime)
      .add("counters", counters.value())
      .add("faults_not_applied", not_applied.value())
      .add("process_faults", process_faults.value())
      .add("fc_failsafe_after_fault_s", failsafe_after >= 0 ? number(failsafe_after, 4) : null())
      .add("fc_modes", modes.value())
      .add("lgmd_params", lgmd_params)
      .add("reasons", reasons.value())
      .document();
}

}  // namespace rig::trial
