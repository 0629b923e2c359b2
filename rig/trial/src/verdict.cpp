#include "rig/trial/verdict.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>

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

}  // namespace

std::string ParamUploadRecord::failure() const {
  if (!requested || accepted()) return "";
  const std::string what = "lgmd.params (" + source + "), set seq " + std::to_string(seq);
  if (!acked)
    return what + ": the detector never acknowledged it (" + std::to_string(attempts) + " sends, " +
           std::to_string(retry_ms) + " ms apart)";
  if (ack.result != protocols::ParamAckResult::accepted)
    return what + ": the detector rejected it: " + protocols::to_string(ack.result) + ", field " + field +
           " (it flies its set seq " + std::to_string(ack.applied_seq) + ")";
  char crcs[64];
  std::snprintf(crcs, sizeof crcs, "0x%04X, sent 0x%04X", ack.params_crc, sent_crc);
  return what + ": the detector acknowledged other parameters (CRC " + crcs + ", its set seq " +
         std::to_string(ack.applied_seq) + ")";
}

Verdict judge(const scenario::PassCriteria& pass, const TrialOutcome& o) {
  Verdict v;
  auto fail = [&](std::string why) { v.reasons.push_back(std::move(why)); };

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
  const bool any_acted =
      std::any_of(o.escapes.begin(), o.escapes.end(), [](const EscapeEvent& e) { return e.acted; });
  if (pass.escape_required && !any_acted)
    fail(o.escapes.empty() ? "no escape command was issued"
                           : "the FC acted on none of the detector's escape commands");
  if (!pass.escape_allowed.empty()) {
    for (const auto& e : o.escapes) {
      if (!e.acted) continue;  // sent while the FC was not flying or in its refractory time
      if (std::find(pass.escape_allowed.begin(), pass.escape_allowed.end(), e.command) ==
          pass.escape_allowed.end()) {
        fail(std::string("escape '") + protocols::to_string(e.command) + "' at t=" + fixed(e.t_s, 3) +
             " s goes toward the threat");
      }
    }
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
                    .add("acted", boolean(e.acted))
                    .value());
  Object counters;
  for (const auto& [name, count] : o.counters) counters.add(name, unsigned_integer(count));
  Array firmwares;
  for (const auto& f : o.firmwares) {
    Object fw;
    fw.add("name", string(f.name)).add("kind", string(f.kind)).add("image", string(f.image));
    if (!f.image_sha256.empty()) fw.add("sha256", string(f.image_sha256));
    firmwares.add(fw.value());
  }
  Array reasons;
  for (const auto& r : v.reasons) reasons.add(string(r));
  Array not_applied;
  for (const auto& f : o.faults_not_applied) not_applied.add(string(f));
  // The parameters the detector acknowledged (null when the scenario sent none).
  Value lgmd_params = null();
  if (o.lgmd_params.requested) {
    const ParamUploadRecord& p = o.lgmd_params;
    Object values;
    for (const auto& [name, text] : p.parameters) values.add(name, string(text));
    char crc[8];
    std::snprintf(crc, sizeof crc, "0x%04X", p.sent_crc);
    Object rec;
    rec.add("source", string(p.source))
        .add("seq", unsigned_integer(p.seq))
        .add("crc", string(crc))
        .add("sends", unsigned_integer(p.attempts))
        .add("acked", boolean(p.acked))
        .add("acked_t_s", p.acked ? number(p.acked_t_s, 4) : null())
        .add("result", p.acked ? string(protocols::to_string(p.ack.result)) : null())
        .add("field", p.acked ? string(p.field) : null())
        .add("applied_seq", p.acked ? unsigned_integer(p.ack.applied_seq) : null())
        .add("accepted", boolean(p.accepted()))
        .add("parameters", values.value());
    lgmd_params = rec.value();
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
      .add("counters", counters.value())
      .add("faults_not_applied", not_applied.value())
      .add("lgmd_params", lgmd_params)
      .add("reasons", reasons.value())
      .document();
}

}  // namespace rig::trial
