#pragma once
// The command lines of `lgmd-rig campaign` and `lgmd-rig sweep` (the sweep
// is a plan made of its arguments, run by the same runner).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rig::campaign {

struct CommonOptions {
  std::string rig_executable;  // this lgmd-rig
  std::string fixtures_dir;
  std::string firmware_dir;
  std::string out_dir;
  unsigned jobs = 0;  // 0: default_jobs()
  uint32_t quantum_us = 2000;
  std::optional<double> duration_s;
  std::optional<uint32_t> save_camera_every;
  // Given to every trial's `lgmd-rig run` after the options above (sweep:
  // --firmware and --board-image).
  std::vector<std::string> trial_args;
};

// lgmd-rig campaign PLAN.yaml [-j N] [--shard I/N] --out DIR
// lgmd-rig campaign merge DIR... --out M
// `args` are the words after "campaign". Exit status: 0 every trial ran (a
// trial that failed its verdict is a result), 1 a trial could not run, the
// campaign was interrupted or merge refused, 2 bad command line or plan.
int campaign_command(const std::vector<std::string>& args, CommonOptions options);

// lgmd-rig sweep: seeds 1..N of each scenario; 0 when at least min_pass
// (default: all) passed and at most max_collisions collided.
int sweep_command(const std::vector<std::string>& scenarios, uint64_t seeds,
                  std::optional<uint64_t> min_pass, std::optional<uint64_t> max_collisions,
                  const CommonOptions& options);

extern const char* const kCampaignUsage;

}  // namespace rig::campaign
