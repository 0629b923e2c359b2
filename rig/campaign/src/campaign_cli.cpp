#include "rig/campaign/campaign_cli.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "rig/campaign/plan.hpp"
#include "rig/campaign/runner.hpp"
#include "rig/campaign/summary.hpp"
#include "rig/scenario/load.hpp"

namespace rig::campaign {
namespace fs = std::filesystem;

const char* const kCampaignUsage =
    "usage: lgmd-rig campaign PLAN.yaml --out DIR [-j N] [--shard I/N] [--fixtures DIR]\n"
    "                         [--firmware-dir DIR] [--duration-s S] [--quantum-us N]\n"
    "       lgmd-rig campaign merge SHARD_DIR... --out DIR\n"
    "\n"
    "Runs every trial of the plan (scenarios x seeds x matrix, docs/campaigns.md) as\n"
    "`lgmd-rig run` processes, N at a time (default: one per CPU this process may use),\n"
    "each in DIR/trials/ID/, and writes DIR/summary.json, junit.xml, timing.json and\n"
    "levels.png. --shard I/N runs trials I-1, I-1+N, ... (1 <= I <= N); merge joins the\n"
    "shards' summaries into the summary one run of the whole plan writes.\n";

namespace {

bool parse_count(const std::string& s, unsigned long max, unsigned long& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9) return false;
  out = std::strtoul(s.c_str(), nullptr, 10);
  return out <= max;
}

int usage_error(const std::string& what) {
  std::fprintf(stderr, "lgmd-rig campaign: %s\n\n%s", what.c_str(), kCampaignUsage);
  return 2;
}

int merge_command(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::vector<Summary> shards;
  double wall = 0;
  for (const auto& d : dirs) {
    std::string error;
    auto s = parse_summary((fs::path(d) / "summary.json").string(), error);
    if (!s) {
      std::fprintf(stderr, "lgmd-rig campaign merge: %s\n", error.c_str());
      return 1;
    }
    // The shards ran side by side: the longest is the campaign's wall time.
    wall = std::max(wall, read_timing((fs::path(d) / "timing.json").string(), *s));
    shards.push_back(std::move(*s));
  }
  std::string error;
  auto merged = merge(shards, error);
  if (!merged) {
    std::fprintf(stderr, "lgmd-rig campaign merge: %s\n", error.c_str());
    return 1;
  }
  if (!write_reports(*merged, out_dir, wall, static_cast<unsigned>(dirs.size()), error)) {
    std::fprintf(stderr, "lgmd-rig campaign merge: %s\n", error.c_str());
    return 1;
  }
  std::printf("merged %zu shards into %s/summary.json: %s\n", dirs.size(), out_dir.c_str(),
              totals_line(*merged, wall, std::to_string(dirs.size()) + " shards side by side").c_str());
  size_t errors = 0;
  for (const auto& t : merged->trials) errors += t.result == "error";
  return errors == 0 ? 0 : 1;
}

void print_failures(const Summary& s) {
  for (const auto& t : s.trials) {
    if (t.result != "pass")
      std::printf("  %s %s: %s\n", t.result.c_str(), t.id.c_str(),
                  t.reasons.empty() ? "" : t.reasons.front().c_str());
    for (const auto& f : t.faults_not_applied)
      std::printf("  WARNING %s: fault configured but never applied: %s\n", t.id.c_str(), f.c_str());
  }
}

}  // namespace

int campaign_command(const std::vector<std::string>& args, CommonOptions o) {
  std::vector<std::string> words;
  uint32_t shard_index = 1, shard_count = 1;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool takes_value = a == "-j" || a == "--jobs" || a == "--shard" || a == "--out" ||
                             a == "--fixtures" || a == "--firmware-dir" || a == "--duration-s" ||
                             a == "--quantum-us";
    if (takes_value && i + 1 >= args.size()) return usage_error(a + " needs a value");
    if (a == "-h" || a == "--help") {
      std::printf("%s", kCampaignUsage);
      return 0;
    } else if (a == "-j" || a == "--jobs") {
      unsigned long n = 0;
      if (!parse_count(args[++i], 4096, n) || n == 0) return usage_error("-j '" + args[i] + "': expected 1..4096");
      o.jobs = static_cast<unsigned>(n);
    } else if (a == "--shard") {
      const std::string v = args[++i];
      const size_t slash = v.find('/');
      unsigned long si = 0, sn = 0;
      if (slash == std::string::npos || !parse_count(v.substr(0, slash), 100000, si) ||
          !parse_count(v.substr(slash + 1), 100000, sn) || sn == 0 || si < 1 || si > sn)
        return usage_error("--shard '" + v + "': expected I/N with 1 <= I <= N");
      shard_index = static_cast<uint32_t>(si);
      shard_count = static_cast<uint32_t>(sn);
    } else if (a == "--out") {
      o.out_dir = args[++i];
    } else if (a == "--fixtures") {
      o.fixtures_dir = args[++i];
    } else if (a == "--firmware-dir") {
      o.firmware_dir = args[++i];
    } else if (a == "--duration-s") {
      char* end = nullptr;
      const double v = std::strtod(args[++i].c_str(), &end);
      if (end == args[i].c_str() || *end != '\0' || !(v >= 0.01 && v <= 3600.0))
        return usage_error("--duration-s '" + args[i] + "': expected seconds in [0.01, 3600]");
      o.duration_s = v;
    } else if (a == "--quantum-us") {
      unsigned long v = 0;
      if (!parse_count(args[++i], 100000, v) || v < 1000 || v % 1000 != 0)
        return usage_error("--quantum-us '" + args[i] + "': expected a multiple of 1000 up to 100000");
      o.quantum_us = static_cast<uint32_t>(v);
    } else if (a.size() > 1 && a[0] == '-') {
      return usage_error("unknown option '" + a + "'");
    } else {
      words.push_back(a);
    }
  }
  if (o.out_dir.empty()) return usage_error("--out DIR is required");
  if (!words.empty() && words[0] == "merge") {
    if (words.size() < 2) return usage_error("merge: name at least one shard folder");
    return merge_command(std::vector<std::string>(words.begin() + 1, words.end()), o.out_dir);
  }
  if (words.size() != 1) return usage_error("name one plan file");

  scenario::Diagnostics diag;
  const auto plan = load_plan(words[0], o.fixtures_dir, diag);
  if (!plan) {
    std::fprintf(stderr, "%s", diag.joined().c_str());
    return 2;
  }
  RunOptions r;
  r.out_dir = o.out_dir;
  r.jobs = o.jobs;
  r.shard_index = shard_index;
  r.shard_count = shard_count;
  r.rig_executable = o.rig_executable;
  r.fixtures_dir = o.fixtures_dir;
  r.firmware_dir = o.firmware_dir;
  r.duration_s = o.duration_s;
  r.save_camera_every = o.save_camera_every;
  r.quantum_us = o.quantum_us;
  r.trial_args = o.trial_args;
  const auto firmware_args = plan->firmware.trial_args();  // the plan's firmware: board images
  r.trial_args.insert(r.trial_args.end(), firmware_args.begin(), firmware_args.end());
  std::string error;
  const auto run = run_campaign(*plan, r, error);
  if (!run) {
    std::fprintf(stderr, "lgmd-rig campaign %s: %s\n", plan->file.c_str(), error.c_str());
    return 2;
  }
  if (!write_reports(run->summary, o.out_dir, run->wall_s, run->jobs, error)) {
    std::fprintf(stderr, "lgmd-rig campaign: %s\n", error.c_str());
    return 1;
  }
  print_failures(run->summary);
  std::printf("campaign %s%s: %s\n", plan->name.c_str(),
              shard_count > 1 ? (" shard " + std::to_string(shard_index) + "/" + std::to_string(shard_count)).c_str() : "",
              totals_line(run->summary, run->wall_s, "-j " + std::to_string(run->jobs)).c_str());
  std::printf("  reports in %s/ (summary.json, junit.xml, timing.json, levels.png; trials/ID/ per trial)\n",
              o.out_dir.c_str());
  size_t errors = 0;
  for (const auto& t : run->summary.trials) errors += t.result == "error";
  return errors == 0 && !run->interrupted ? 0 : 1;
}

int sweep_command(const std::vector<std::string>& scenarios, uint64_t seeds,
                  std::optional<uint64_t> min_pass, std::optional<uint64_t> max_collisions,
                  const CommonOptions& o) {
  std::vector<PlanScenario> list;
  for (const auto& s : scenarios) {
    list.push_back({s, resolve_scenario(s, ".", o.fixtures_dir)});
    scenario::Diagnostics diag;
    if (!scenario::load_scenario(list.back().file, o.fixtures_dir, diag)) {
      std::fprintf(stderr, "%s", diag.joined().c_str());
      return 1;
    }
  }
  const Plan plan = sweep_plan(list, seeds);
  RunOptions r;
  r.out_dir = o.out_dir.empty() ? "out/sweep" : o.out_dir;
  r.jobs = o.jobs;
  r.rig_executable = o.rig_executable;
  r.fixtures_dir = o.fixtures_dir;
  r.firmware_dir = o.firmware_dir;
  r.duration_s = o.duration_s;
  r.save_camera_every = o.save_camera_every;
  r.quantum_us = o.quantum_us;
  r.trial_args = o.trial_args;
  std::string error;
  const auto run = run_campaign(plan, r, error);
  if (!run || !write_reports(run->summary, r.out_dir, run->wall_s, run->jobs, error)) {
    std::fprintf(stderr, "lgmd-rig sweep: %s\n", error.c_str());
    return 1;
  }
  uint64_t passed = 0, collisions = 0;
  for (const auto& t : run->summary.trials) {
    passed += t.result == "pass";
    collisions += t.collided;
  }
  const uint64_t trials = run->summary.trials.size();
  const uint64_t need = min_pass.value_or(trials);
  print_failures(run->summary);
  std::printf("\nsweep: %llu of %llu trials passed (need %llu)\n", static_cast<unsigned long long>(passed),
              static_cast<unsigned long long>(trials), static_cast<unsigned long long>(need));
  std::printf("sweep: %llu collided", static_cast<unsigned long long>(collisions));
  if (max_collisions) std::printf(" (at most %llu allowed)", static_cast<unsigned long long>(*max_collisions));
  std::printf("\nsweep: %s\n  reports in %s/ (summary.json, junit.xml, levels.png)\n",
              totals_line(run->summary, run->wall_s, "-j " + std::to_string(run->jobs)).c_str(), r.out_dir.c_str());
  const bool collisions_ok = !max_collisions || collisions <= *max_collisions;
  return passed >= need && collisions_ok && !run->interrupted ? 0 : 1;
}

}  // namespace rig::campaign
