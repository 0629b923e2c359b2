#pragma once
// A campaign plan: scenarios x seeds x a fault matrix. Each matrix key names
// a scenario field by its path ("links.detector_fc.faults.bit_error_rate"),
// each with a list of values; every combination of one value per key, for
// every scenario and seed, is one trial.
//
//   name: smoke
//   scenarios: [hover-push-left, hover-push-right]   # names or paths (relative to the plan)
//   seeds: [1, 2]                                    # or {first: 1, count: 10}
//   duration_s: 4                                    # optional: every trial's length
//   save_camera_every: 0                             # optional (default 0: no frames)
//   matrix:
//     links.detector_fc.faults.bit_error_rate: [0, 1e-4]
//   firmware:                                        # optional: what flies every trial
//     fc: board                                      # host (default) or board
//     detector: host
//     fc_image: build-arm/bin/fc-firmware.elf        # optional, relative to the working
//     detector_image: build-arm/bin/lgmd-detector.elf  # folder (the defaults shown)
//
// The schema is docs/campaigns.md; load_plan() checks every field and reports
// "file:line: field: what is wrong", as the scenario loader does.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rig/scenario/yaml_fields.hpp"

namespace rig::campaign {

struct MatrixAxis {
  std::string key;                  // scenario field path
  std::vector<YAML::Node> values;   // each as written in the plan
  std::vector<std::string> labels;  // each value as text (summary, plots)
  int line = 0;                     // where the key is, for errors
};

struct PlanScenario {
  std::string name;  // as the plan names it
  std::string file;  // resolved path
};

// Which firmware builds the plan's trials fly (lgmd-rig run --firmware,
// --board-image). An image is named by absolute path and its bytes are in
// the plan's digest, so shards flown with other images do not merge.
struct PlanFirmware {
  bool fc_board = false;
  bool detector_board = false;
  std::string fc_image;        // absolute; set when fc_board
  std::string detector_image;  // absolute; set when detector_board
  bool any_board() const { return fc_board || detector_board; }
  // The trial command-line words (empty for host builds only).
  std::vector<std::string> trial_args() const;
};

struct Plan {
  std::string file;
  std::string name;
  std::string description;
  std::vector<PlanScenario> scenarios;
  std::vector<uint64_t> seeds;
  std::vector<MatrixAxis> matrix;
  std::optional<double> duration_s;
  uint32_t save_camera_every = 0;
  PlanFirmware firmware;
  std::string digest;  // of the plan's meaning, so merge refuses shards of different plans
};

// One trial of a plan, in the plan's order: scenario slowest, then the
// matrix (first key slowest), then the seed.
struct TrialSpec {
  size_t index = 0;
  std::string id;  // "t0003-hover-push-left-c1-s2": the trial's folder under trials/
  const PlanScenario* scenario = nullptr;
  uint64_t seed = 0;
  std::vector<size_t> level;  // per matrix axis, the index of its value
};

std::optional<Plan> load_plan(const std::string& path, const std::string& fixtures_dir,
                              scenario::Diagnostics& diag);

std::vector<TrialSpec> expand(const Plan& plan);

// A plan made on the command line (lgmd-rig sweep): scenarios x seeds 1..N.
Plan sweep_plan(const std::vector<PlanScenario>& scenarios, uint64_t seeds);

// Shard i of n (1-based): trials whose index % n == i - 1.
bool in_shard(const TrialSpec& t, uint32_t shard_index, uint32_t shard_count);

// A scenario name as the CLI resolves it: a file path, else
// fixtures/scenarios/NAME.yaml.
std::string resolve_scenario(const std::string& name, const std::string& base_dir,
                             const std::string& fixtures_dir);

}  // namespace rig::campaign
