#include "rig/trial/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rig::trial {

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace

Verdict judge(const scenario::PassCriteria& pass, const TrialOutcome& o) {
  Verdict v;
  auto fail = [&](std::string why) { v.reasons.push_back(std::move(why)); };

  if (!o.firmware_failure.empty()) fail("firmware failure: " + o.firmware_failure);
  if (!o.completed) fail("trial stopped at t=" + fixed(o.sim_time_s, 3) + " s before its end");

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
  v.passed = v.reasons.empty();
  return v;
}

std::string verdict_json(const Verdict& v, const TrialOutcome& o) {
  std::string j = "{\n";
  j += "  \"result\": " + json_string(v.passed ? "pass" : "fail") + ",\n";
  j += "  \"scenario\": " + json_string(o.scenario) + ",\n";
  j += "  \"seed\": " + std::to_string(o.seed) + ",\n";
  j += "  \"collided\": " + std::string(o.collisions.empty() ? "false" : "true") + ",\n";
  j += "  \"collisions\": [";
  for (size_t i = 0; i < o.collisions.size(); ++i) {
    j += std::string(i ? ", " : "") + "{\"t_s\": " + fixed(o.collisions[i].t_s, 4) +
         ", \"with\": " + json_string(o.collisions[i].with) + "}";
  }
  j += "],\n";
  // No obstacle at all leaves the clearance infinite, which JSON cannot hold.
  j += "  \"min_clearance_m\": " + (std::isfinite(o.min_clearance_m) ? fixed(o.min_clearance_m, 4) : "null") + ",\n";
  j += "  \"min_clearance_to\": " + json_string(o.min_clearance_to) + ",\n";
  j += "  \"min_clearance_t_s\": " + fixed(o.min_clearance_t_s, 4) + ",\n";
  j += "  \"escapes\": [";
  for (size_t i = 0; i < o.escapes.size(); ++i) {
    j += std::string(i ? ", " : "") + "{\"t_s\": " + fixed(o.escapes[i].t_s, 4) +
         ", \"command\": " + json_string(protocols::to_string(o.escapes[i].command)) +
         ", \"detector_seq\": " + std::to_string(o.escapes[i].detector_seq) +
         ", \"acted\": " + (o.escapes[i].acted ? "true" : "false") + "}";
  }
  j += "],\n";
  j += "  \"firmware_failure\": " + json_string(o.firmware_failure) + ",\n";
  j += "  \"completed\": " + std::string(o.completed ? "true" : "false") + ",\n";
  j += "  \"sim_time_s\": " + fixed(o.sim_time_s, 4) + ",\n";
  j += "  \"wall_time_s\": " + fixed(o.wall_time_s, 3) + ",\n";
  j += "  \"real_time_factor\": " +
       fixed(o.wall_time_s > 0 ? o.sim_time_s / o.wall_time_s : 0.0, 2) + ",\n";
  j += "  \"counters\": {";
  for (size_t i = 0; i < o.counters.size(); ++i) {
    j += std::string(i ? ", " : "") + json_string(o.counters[i].first) + ": " +
         std::to_string(o.counters[i].second);
  }
  j += "},\n";
  j += "  \"faults_not_applied\": [";
  for (size_t i = 0; i < o.faults_not_applied.size(); ++i)
    j += std::string(i ? ", " : "") + json_string(o.faults_not_applied[i]);
  j += "],\n";
  j += "  \"reasons\": [";
  for (size_t i = 0; i < v.reasons.size(); ++i)
    j += std::string(i ? ", " : "") + json_string(v.reasons[i]);
  j += "]\n}\n";
  return j;
}

}  // namespace rig::trial
