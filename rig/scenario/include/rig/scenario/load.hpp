#pragma once
#include <optional>
#include <string>

#include "rig/scenario/scenario.hpp"
#include "rig/scenario/yaml_fields.hpp"

namespace rig::scenario {

// Reads and checks a scenario file. On any error returns nullopt and fills
// diag with one line per problem ("file:line: field: what is wrong").
// Relative paths inside the file (vehicle, lgmd.params) are resolved against
// the scenario's folder; `fixtures_dir` resolves bare vehicle names
// ("quad330" -> fixtures_dir/vehicles/quad330.yaml).
std::optional<Scenario> load_scenario(const std::string& path, const std::string& fixtures_dir,
                                      Diagnostics& diag);

// The same checks on a document already in memory; `path` names it in
// errors and anchors its relative paths.
std::optional<Scenario> load_scenario_text(const std::string& text, const std::string& path,
                                           const std::string& fixtures_dir, Diagnostics& diag);

}  // namespace rig::scenario
