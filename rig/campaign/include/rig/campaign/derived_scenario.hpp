#pragma once
// A trial's own scenario file: the plan's scenario with each matrix key set
// to the trial's value, written into the trial's folder (so the trial can be
// rerun alone: `lgmd-rig run trials/ID/scenario.yaml --seed S`) and checked
// by the scenario loader like any other file.
#include <string>

#include "rig/campaign/plan.hpp"

namespace rig::campaign {

// Writes the file; false with `error` naming the plan's line and the field
// when a key cannot be set (it runs through a value that is not a mapping)
// or the result fails the scenario schema (the loader's errors, each with
// the matrix key and value that produced it).
bool write_trial_scenario(const Plan& plan, const TrialSpec& trial, const std::string& path,
                          const std::string& fixtures_dir, std::string& error);

// Sets `key` (a dotted field path; a number indexes a list: intruders.0.size_m)
// in `root` to `value`, creating mappings on the way. False with `error` when
// the path runs through a scalar or past the end of a list.
bool set_field(YAML::Node root, const std::string& key, const YAML::Node& value, std::string& error);

}  // namespace rig::campaign
