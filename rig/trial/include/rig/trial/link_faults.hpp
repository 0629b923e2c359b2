#pragma once
// A scenario's link faults as the link model takes them, and the check that
// each configured fault actually struck: a fault that was set but never
// applied (a rate too small for the trial's traffic, a window after its
// end, a link that carried nothing) is named in verdict.json, never silent.
#include <string>
#include <vector>

#include "rig/links/fault_config.hpp"
#include "rig/links/fault_counts.hpp"
#include "rig/scenario/scenario.hpp"

namespace rig::trial {

links::FaultConfig faults_from(const scenario::LinkFaults& f);

// The scenario fields of `f` that are set (non-zero, non-empty) while the
// counts they drive stayed zero, each as prefix + field
// ("links.radio.faults.silent_windows").
std::vector<std::string> faults_not_applied(const scenario::LinkFaults& f, const links::FaultCounts& c,
                                            const std::string& prefix);

}  // namespace rig::trial
