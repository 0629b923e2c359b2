#pragma once
// What a campaign found: one record per trial (its parameters and what its
// verdict.json said), written as summary.json. The summary holds only what
// the same plan gives on any machine (no wall times, no paths, no shard of
// origin in the records), so that shards merged give byte for byte the file
// one run writes; wall times go to timing.json.
//
// Numbers read from a verdict keep their text, so a summary read back and
// written again is the same bytes (merge relies on it).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rig/campaign/plan.hpp"

namespace rig::campaign {

struct EscapeRecord {
  std::string t_s;  // as in the verdict
  std::string command;
  std::string acted = "false";  // as in the verdict: true, false, or null (no report from the FC)
  std::string fc_decision;      // the FC's reported decision, or "unknown (no report received)"
};

using TextPairs = std::vector<std::pair<std::string, std::string>>;

struct TrialRecord {
  size_t index = 0;
  std::string id;
  std::string scenario;
  uint64_t seed = 0;
  TextPairs parameters;         // matrix key -> value, as the plan wrote it
  std::string result = "error";  // pass | fail | error (no verdict: the trial did not run)
  bool collided = false;
  std::string min_clearance_m = "null";
  std::string min_clearance_to;
  std::string sim_time_s = "0";
  std::vector<EscapeRecord> escapes;
  TextPairs counters;           // name -> count, in the verdict's order
  std::vector<std::string> faults_not_applied;
  std::vector<std::string> reasons;
  double wall_time_s = 0;       // timing.json only
};

struct Summary {
  std::string plan;
  std::string digest;
  size_t trials_total = 0;         // in the whole plan
  uint32_t shard_index = 1, shard_count = 1;
  std::vector<std::string> matrix_keys;
  std::vector<TrialRecord> trials;  // ascending index
};

// The record of a trial that ran in `dir` (reads dir/verdict.json). When
// there is no readable verdict the record says error, with `failure` (how
// the child ended) as its reason.
TrialRecord read_trial(const Plan& plan, const TrialSpec& spec, const std::string& dir,
                       const std::string& failure);

// The trials of each level of one matrix key ("scenario": of each scenario),
// in the order the levels first appear: how many, how many passed, and the
// clearances they kept (sorted; trials with nothing to keep clear of have none).
struct Level {
  std::string value;
  size_t trials = 0;
  size_t passed = 0;
  std::vector<double> clearances_m;
};
std::vector<Level> levels_of(const Summary& s, const std::string& key);

std::string summary_json(const Summary& s);
// Reads a summary.json back; nullopt with `error` naming the file and what is wrong.
std::optional<Summary> parse_summary(const std::string& path, std::string& error);

// timing.json: each trial's wall time and the campaign's throughput.
std::string timing_json(const Summary& s, double campaign_wall_s, unsigned jobs);
// Reads timing.json's per-trial wall times into `s` and returns the
// campaign's wall time (missing file: 0, times left at 0).
double read_timing(const std::string& path, Summary& s);

// Joins shards of one plan into the summary of the whole plan: all from the
// same plan (digest), no trial twice, every trial present.
std::optional<Summary> merge(const std::vector<Summary>& shards, std::string& error);

// Text helpers shared by the report writers.
std::string json_string(const std::string& s);
bool is_json_number(const std::string& s);
double sim_seconds(const Summary& s);

}  // namespace rig::campaign
