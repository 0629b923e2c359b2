#pragma once
// Judges a trial's outcome against the scenario's pass criteria, and writes
// verdict.json. A verdict lists every reason a trial failed, not just the
// first, so that one run tells the whole story.
#include <string>
#include <vector>

#include "rig/scenario/scenario.hpp"
#include "rig/trial/outcome.hpp"

namespace rig::trial {

struct Verdict {
  bool passed = false;
  std::vector<std::string> reasons;  // empty when passed
};

Verdict judge(const scenario::PassCriteria& pass, const TrialOutcome& outcome);

// The first process fault that struck (outcome.process_faults), or < 0.
double first_process_fault_s(const TrialOutcome& outcome);
// The first fault a failsafe is judged against: the earlier of the first
// process fault and the first sensor-bus outage (outcome.bus_outage_s), or < 0.
double first_fault_s(const TrialOutcome& outcome);
// How long after it the FC's telemetry first reported failsafe or land (0:
// already in it), or < 0: never (pass.failsafe_within_s judges this).
double failsafe_after_fault_s(const TrialOutcome& outcome);

// The verdict as a JSON document (keys in a fixed order; numbers with fixed
// precision) with at least: result, collided, min_clearance_m, escapes
// [{t_s, command}], sim_time_s, wall_time_s.
std::string verdict_json(const Verdict& verdict, const TrialOutcome& outcome);

}  // namespace rig::trial
