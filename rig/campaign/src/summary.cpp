#include "rig/campaign/summary.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

namespace rig::campaign {
namespace fs = std::filesystem;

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

bool is_json_number(const std::string& s) {
  static const std::regex number(R"(-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?)");
  return std::regex_match(s, number);
}

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string value_json(const std::string& text) {
  return is_json_number(text) ? text : json_string(text);
}

std::string number_text(const YAML::Node& n, const std::string& fallback) {
  return n && n.IsScalar() && is_json_number(n.Scalar()) ? n.Scalar() : fallback;
}

std::string text(const YAML::Node& n) { return n && n.IsScalar() ? n.Scalar() : std::string(); }

bool flag(const YAML::Node& n) { return n && n.IsScalar() && n.Scalar() == "true"; }

std::vector<std::string> strings(const YAML::Node& n) {
  std::vector<std::string> out;
  if (n && n.IsSequence())
    for (const auto& item : n) out.push_back(text(item));
  return out;
}

TextPairs pairs(const YAML::Node& n) {
  TextPairs out;
  if (n && n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it) out.emplace_back(it->first.Scalar(), text(it->second));
  return out;
}

std::vector<EscapeRecord> escapes(const YAML::Node& n) {
  std::vector<EscapeRecord> out;
  if (n && n.IsSequence())
    for (const auto& e : n) {
      const YAML::Node acted = e["acted"];
      const std::string acted_text = acted && acted.IsScalar() && (acted.Scalar() == "true" || acted.Scalar() == "false")
                                         ? acted.Scalar()
                                         : "null";
      out.push_back({number_text(e["t_s"], "0"), text(e["command"]), acted_text, text(e["fc_decision"])});
    }
  return out;
}

template <typename T, typename F>
std::string json_list(const std::vector<T>& items, F each) {
  std::string j = "[";
  for (size_t i = 0; i < items.size(); ++i) j += (i ? ", " : "") + each(items[i]);
  return j + "]";
}

std::string pairs_json(const TextPairs& p) {
  std::string j = "{";
  for (size_t i = 0; i < p.size(); ++i)
    j += (i ? ", " : "") + json_string(p[i].first) + ": " + value_json(p[i].second);
  return j + "}";
}

}  // namespace

TrialRecord read_trial(const Plan& plan, const TrialSpec& spec, const std::string& dir,
                       const std::string& failure) {
  TrialRecord r;
  r.index = spec.index;
  r.id = spec.id;
  r.scenario = fs::path(spec.scenario->name).stem().string();
  r.seed = spec.seed;
  for (size_t k = 0; k < plan.matrix.size(); ++k)
    r.parameters.emplace_back(plan.matrix[k].key, plan.matrix[k].labels[spec.level[k]]);
  const fs::path verdict = fs::path(dir) / "verdict.json";
  YAML::Node v;
  try {
    if (fs::is_regular_file(verdict)) v = YAML::LoadFile(verdict.string());
  } catch (const std::exception& e) {
    r.reasons.push_back("verdict.json unreadable: " + std::string(e.what()));
  }
  if (!v || !v.IsMap() || !v["result"]) {
    r.result = "error";
    r.reasons.push_back(failure.empty() ? "the trial wrote no verdict.json" : failure);
    return r;
  }
  r.result = text(v["result"]) == "pass" ? "pass" : "fail";
  r.collided = flag(v["collided"]);
  r.min_clearance_m = number_text(v["min_clearance_m"], "null");
  r.min_clearance_to = text(v["min_clearance_to"]);
  r.sim_time_s = number_text(v["sim_time_s"], "0");
  r.escapes = escapes(v["escapes"]);
  r.counters = pairs(v["counters"]);
  r.faults_not_applied = strings(v["faults_not_applied"]);
  r.reasons = strings(v["reasons"]);
  if (v["wall_time_s"]) r.wall_time_s = std::strtod(text(v["wall_time_s"]).c_str(), nullptr);
  return r;
}

std::vector<Level> levels_of(const Summary& s, const std::string& key) {
  std::vector<Level> levels;
  std::map<std::string, size_t> at;
  for (const auto& t : s.trials) {
    std::string value = t.scenario;
    for (const auto& [k, v] : t.parameters)
      if (k == key) value = v;
    const auto [it, added] = at.emplace(value, levels.size());
    if (added) levels.push_back(Level{value, 0, 0, {}});
    Level& level = levels[it->second];
    ++level.trials;
    level.passed += t.result == "pass";
    if (t.min_clearance_m != "null") level.clearances_m.push_back(std::strtod(t.min_clearance_m.c_str(), nullptr));
  }
  for (Level& level : levels) std::sort(level.clearances_m.begin(), level.clearances_m.end());
  return levels;
}

std::string summary_json(const Summary& s) {
  size_t passed = 0, failed = 0, errors = 0;
  for (const auto& t : s.trials) (t.result == "pass" ? passed : t.result == "fail" ? failed : errors)++;
  std::string j = "{\n";
  j += "  \"plan\": " + json_string(s.plan) + ",\n";
  j += "  \"plan_digest\": " + json_string(s.digest) + ",\n";
  if (s.shard_count > 1)
    j += "  \"shard\": " + json_string(std::to_string(s.shard_index) + "/" + std::to_string(s.shard_count)) + ",\n";
  j += "  \"trials_total\": " + std::to_string(s.trials_total) + ",\n";
  j += "  \"trials\": " + std::to_string(s.trials.size()) + ",\n";
  j += "  \"passed\": " + std::to_string(passed) + ",\n";
  j += "  \"failed\": " + std::to_string(failed) + ",\n";
  j += "  \"errors\": " + std::to_string(errors) + ",\n";
  j += "  \"matrix_keys\": " + json_list(s.matrix_keys, json_string) + ",\n";

  // Per level of each matrix key (and per scenario): pass rate and clearance.
  j += "  \"levels\": [";
  std::vector<std::string> axes = s.matrix_keys;
  axes.push_back("scenario");
  bool first = true;
  for (const auto& key : axes) {
    for (const Level& level : levels_of(s, key)) {
      const std::string& value = level.value;
      const size_t pass = level.passed;
      const std::vector<double>& clear = level.clearances_m;
      j += std::string(first ? "\n" : ",\n") + "    {\"key\": " + json_string(key) +
           ", \"value\": " + (key == "scenario" ? json_string(value) : value_json(value)) +
           ", \"trials\": " + std::to_string(level.trials) + ", \"passed\": " + std::to_string(pass) +
           ", \"pass_rate\": " + fixed(static_cast<double>(pass) / static_cast<double>(level.trials), 4) +
           ", \"min_clearance_m\": " + (clear.empty() ? "null" : fixed(clear.front(), 4)) +
           ", \"median_clearance_m\": " + (clear.empty() ? "null" : fixed(clear[clear.size() / 2], 4)) + "}";
      first = false;
    }
  }
  j += first ? "],\n" : "\n  ],\n";

  j += "  \"results\": [";
  for (size_t i = 0; i < s.trials.size(); ++i) {
    const auto& t = s.trials[i];
    j += std::string(i ? ",\n" : "\n") + "    {\"index\": " + std::to_string(t.index) +
         ", \"id\": " + json_string(t.id) + ", \"scenario\": " + json_string(t.scenario) +
         ", \"seed\": " + std::to_string(t.seed) + ",\n     \"parameters\": " + pairs_json(t.parameters) +
         ",\n     \"result\": " + json_string(t.result) +
         ", \"collided\": " + (t.collided ? "true" : "false") +
         ", \"min_clearance_m\": " + t.min_clearance_m +
         ", \"min_clearance_to\": " + json_string(t.min_clearance_to) +
         ", \"sim_time_s\": " + t.sim_time_s +
         ",\n     \"escapes\": " + json_list(t.escapes, [](const EscapeRecord& e) {
           return "{\"t_s\": " + e.t_s + ", \"command\": " + json_string(e.command) +
                  ", \"acted\": " + e.acted + ", \"fc_decision\": " + json_string(e.fc_decision) + "}";
         }) +
         ",\n     \"faults_not_applied\": " + json_list(t.faults_not_applied, json_string) +
         ",\n     \"reasons\": " + json_list(t.reasons, json_string) +
         ",\n     \"counters\": " + pairs_json(t.counters) + "}";
  }
  j += s.trials.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return j;
}

std::optional<Summary> parse_summary(const std::string& path, std::string& error) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    error = path + ": cannot read: " + e.what();
    return std::nullopt;
  }
  if (!root.IsMap() || !root["plan_digest"] || !root["results"] || !root["results"].IsSequence()) {
    error = path + ": not a campaign summary (no plan_digest or results)";
    return std::nullopt;
  }
  Summary s;
  s.plan = text(root["plan"]);
  s.digest = text(root["plan_digest"]);
  s.trials_total = std::strtoull(text(root["trials_total"]).c_str(), nullptr, 10);
  const std::string shard = text(root["shard"]);
  if (!shard.empty() && std::sscanf(shard.c_str(), "%u/%u", &s.shard_index, &s.shard_count) != 2) {
    error = path + ": shard '" + shard + "' is not I/N";
    return std::nullopt;
  }
  s.matrix_keys = strings(root["matrix_keys"]);
  for (const auto& t : root["results"]) {
    TrialRecord r;
    r.index = std::strtoull(text(t["index"]).c_str(), nullptr, 10);
    r.id = text(t["id"]);
    r.scenario = text(t["scenario"]);
    r.seed = std::strtoull(text(t["seed"]).c_str(), nullptr, 10);
    r.parameters = pairs(t["parameters"]);
    r.result = text(t["result"]);
    r.collided = flag(t["collided"]);
    r.min_clearance_m = number_text(t["min_clearance_m"], "null");
    r.min_clearance_to = text(t["min_clearance_to"]);
    r.sim_time_s = number_text(t["sim_time_s"], "0");
    r.escapes = escapes(t["escapes"]);
    r.faults_not_applied = strings(t["faults_not_applied"]);
    r.reasons = strings(t["reasons"]);
    r.counters = pairs(t["counters"]);
    if (r.id.empty() || (r.result != "pass" && r.result != "fail" && r.result != "error")) {
      error = path + ": trial " + std::to_string(r.index) + " has no id or result";
      return std::nullopt;
    }
    s.trials.push_back(std::move(r));
  }
  return s;
}

double sim_seconds(const Summary& s) {
  double total = 0;
  for (const auto& t : s.trials) total += std::strtod(t.sim_time_s.c_str(), nullptr);
  return total;
}

std::string timing_json(const Summary& s, double campaign_wall_s, unsigned jobs) {
  const double sim = sim_seconds(s);
  std::string j = "{\n  \"jobs\": " + std::to_string(jobs) + ",\n";
  j += "  \"wall_time_s\": " + fixed(campaign_wall_s, 3) + ",\n";
  j += "  \"sim_time_s\": " + fixed(sim, 3) + ",\n";
  j += "  \"sim_s_per_wall_s\": " + fixed(campaign_wall_s > 0 ? sim / campaign_wall_s : 0.0, 3) + ",\n";
  j += "  \"trials\": {";
  for (size_t i = 0; i < s.trials.size(); ++i)
    j += std::string(i ? ", " : "") + json_string(s.trials[i].id) + ": " + fixed(s.trials[i].wall_time_s, 3);
  return j + "}\n}\n";
}

double read_timing(const std::string& path, Summary& s) {
  if (!fs::is_regular_file(path)) return 0.0;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    const YAML::Node trials = root["trials"];
    if (trials && trials.IsMap())
      for (auto& t : s.trials)
        if (trials[t.id]) t.wall_time_s = std::strtod(text(trials[t.id]).c_str(), nullptr);
    return std::strtod(text(root["wall_time_s"]).c_str(), nullptr);
  } catch (const std::exception&) {
    // Wall times only feed junit's time attributes and the throughput line;
    // a broken timing file leaves them 0.
    return 0.0;
  }
}

std::optional<Summary> merge(const std::vector<Summary>& shards, std::string& error) {
  if (shards.empty()) {
    error = "nothing to merge";
    return std::nullopt;
  }
  Summary m;
  m.plan = shards.front().plan;
  m.digest = shards.front().digest;
  m.trials_total = shards.front().trials_total;
  m.matrix_keys = shards.front().matrix_keys;
  std::map<size_t, const TrialRecord*> by_index;
  for (size_t i = 0; i < shards.size(); ++i) {
    const auto& s = shards[i];
    if (s.digest != m.digest || s.trials_total != m.trials_total) {
      error = "shard " + std::to_string(i + 1) + " is of another plan (" + s.plan + ", digest " + s.digest +
              ") than the first (" + m.plan + ", digest " + m.digest + ")";
      return std::nullopt;
    }
    for (const auto& t : s.trials) {
      if (!by_index.emplace(t.index, &t).second) {
        error = "trial " + t.id + " is in more than one shard";
        return std::nullopt;
      }
    }
  }
  std::string missing;
  size_t n_missing = 0;
  for (size_t k = 0; k < m.trials_total; ++k) {
    if (by_index.count(k)) continue;
    if (++n_missing <= 5) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  if (n_missing > 0 || by_index.size() != m.trials_total) {
    error = std::to_string(n_missing) + " of the plan's " + std::to_string(m.trials_total) +
            " trials are in no shard (indices " + missing + (n_missing > 5 ? ", ..." : "") + ")";
    return std::nullopt;
  }
  for (const auto& [index, t] : by_index) m.trials.push_back(*t);
  return m;
}

}  // namespace rig::campaign
