#pragma once
// Runs a plan's trials (or one shard of them) as child `lgmd-rig run`
// processes, up to `jobs` at a time, each in OUT/trials/ID/ with its own
// scenario file and run.log; shows a progress line; collects each trial's
// verdict into the summary and writes the reports.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "rig/campaign/plan.hpp"
#include "rig/campaign/summary.hpp"

namespace rig::campaign {

struct RunOptions {
  std::string out_dir;
  unsigned jobs = 0;  // 0: default_jobs()
  uint32_t shard_index = 1, shard_count = 1;
  std::string rig_executable;  // the lgmd-rig to run each trial with
  std::string fixtures_dir;
  std::string firmware_dir;    // empty: the child's default (beside lgmd-rig)
  std::optional<double> duration_s;         // overrides the plan's
  std::optional<uint32_t> save_camera_every;  // overrides the plan's
  uint32_t quantum_us = 2000;
  std::vector<std::string> trial_args;  // appended to every trial's command line
  FILE* progress = stderr;  // the progress line (rewritten in place on a terminal)
};

struct CampaignRun {
  Summary summary;
  double wall_s = 0;
  unsigned jobs = 1;
  bool interrupted = false;  // SIGINT/SIGTERM: the trials not run are errors "not run"
};

// How many trials run at once by default: the CPUs this process may run on
// (its affinity mask, which a batch scheduler's cpuset narrows), capped by
// SLURM_CPUS_PER_TASK when set. A trial is three processes in lockstep, of
// which about one runs at any moment, so one trial per CPU keeps the machine
// busy without oversubscribing it.
unsigned default_jobs();

// False with `error` when the output folder or a trial's scenario cannot be
// written (nothing is started then). Trials that fail or crash are results.
std::optional<CampaignRun> run_campaign(const Plan& plan, const RunOptions& options, std::string& error);

// summary.json, junit.xml, timing.json, levels.png into out_dir.
bool write_reports(const Summary& s, const std::string& out_dir, double wall_s, unsigned jobs,
                   std::string& error);

// "8 trials: 7 passed, 1 failed, 0 errors; 112.0 s simulated in 45.2 s wall:
// 2.48 simulated s per wall s (HOW)", HOW such as "-j 2" or "2 shards".
std::string totals_line(const Summary& s, double wall_s, const std::string& how);

}  // namespace rig::campaign
