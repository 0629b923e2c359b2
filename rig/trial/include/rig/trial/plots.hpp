#pragma once
// The trial's figures: the trajectory seen from above and from the side with
// the obstacles and intruder paths drawn, and the C-LGMD potentials over time
// with the escape commands marked.
#include <string>

#include "rig/scenario/scenario.hpp"
#include "rig/trial/outcome.hpp"
#include "rig/trial/timeline.hpp"

namespace rig::trial {

bool write_trajectory_png(const scenario::Scenario& s, const Timeline& timeline,
                          const TrialOutcome& outcome, const std::string& path,
                          std::string& error);

bool write_potentials_png(const scenario::Scenario& s, const Timeline& timeline,
                          const TrialOutcome& outcome, float spike_threshold,
                          const std::string& path, std::string& error);

}  // namespace rig::trial
