#include "rig/campaign/runner.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "rig/campaign/derived_scenario.hpp"
#include "rig/campaign/junit.hpp"
#include "rig/campaign/levels_plot.hpp"

extern char** environ;

namespace rig::campaign {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;  // set by the handler only; read by the loop
void on_stop_signal(int sig) { g_stop_signal = sig; }

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string clock_text(double s) {
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

std::string exit_text(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return "ended with wait status " + std::to_string(status);
}

std::string log_tail(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!all.empty() && (all.back() == '\n' || all.back() == '\r')) all.pop_back();
  return all.size() > 400 ? "..." + all.substr(all.size() - 400) : all;
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& log, std::string& error) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    error = "cannot start " + args[0] + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

class Progress {
 public:
  Progress(FILE* out, size_t total) : out_(out), total_(total), tty_(out && ::isatty(::fileno(out))) {}
  void show(size_t done, size_t passed, size_t failed, size_t errors, size_t running, double elapsed_s,
            bool force) {
    if (!out_) return;
    if (!force && !tty_) return;  // a log gets one line per finished trial, not a ticker
    std::string left = "?";
    if (done > 0) left = clock_text(elapsed_s / static_cast<double>(done) * static_cast<double>(total_ - done));
    if (done == total_) left = "0:00";
    char line[256];
    std::snprintf(line, sizeof line, "campaign: %zu/%zu done, %zu passed, %zu failed, %zu errors, %zu running, %s elapsed, ~%s left",
                  done, total_, passed, failed, errors, running, clock_text(elapsed_s).c_str(), left.c_str());
    if (tty_)
      std::fprintf(out_, "\r%s\033[K", line);
    else
      std::fprintf(out_, "%s\n", line);
    std::fflush(out_);
  }
  void end() {
    if (out_ && tty_) std::fprintf(out_, "\n");
  }

 private:
  FILE* out_;
  size_t total_;
  bool tty_;
};

}  // namespace

unsigned default_jobs() {
  unsigned n = 1;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    n = static_cast<unsigned>(std::max(1, CPU_COUNT(&set)));
  else
    n = static_cast<unsigned>(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
  if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK")) {
    const long s = std::strtol(slurm, nullptr, 10);
    if (s > 0) n = std::min(n, static_cast<unsigned>(s));
  }
  return n;
}

std::string totals_line(const Summary& s, double wall_s, const std::string& how) {
  size_t passed = 0, failed = 0, errors = 0;
  for (const auto& t : s.trials) (t.result == "pass" ? passed : t.result == "fail" ? failed : errors)++;
  const double sim = sim_seconds(s);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%zu trials: %zu passed, %zu failed, %zu errors; %.1f s simulated in %.1f s wall: "
                "%.2f simulated s per wall s (%s)",
                s.trials.size(), passed, failed, errors, sim, wall_s, wall_s > 0 ? sim / wall_s : 0.0, how.c_str());
  return buf;
}

bool write_reports(const Summary& s, const std::string& out_dir, double wall_s, unsigned jobs,
                   std::string& error) {
  const fs::path out(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  for (const auto& [name, text] : {std::pair<const char*, std::string>{"summary.json", summary_json(s)},
                                   {"junit.xml", junit_xml(s)},
                                   {"timing.json", timing_json(s, wall_s, jobs)}}) {
    std::ofstream f(out / name, std::ios::binary);
    f << text;
    if (!f) {
      error = "cannot write " + (out / name).string();
      return false;
    }
  }
  if (s.trials.empty()) return true;  // nothing to draw (a shard with no trials)
  return write_levels_png(s, (out / "levels.png").string(), error);
}

std::optional<CampaignRun> run_campaign(const Plan& plan, const RunOptions& o, std::string& error) {
  const auto t0 = Clock::now();
  const auto all = expand(plan);
  std::vector<const TrialSpec*> mine;
  for (const auto& t : all)
    if (in_shard(t, o.shard_index, o.shard_count)) mine.push_back(&t);

  const fs::path out(o.out_dir);
  std::error_code ec;
  fs::create_directories(out / "trials", ec);
  if (ec) {
    error = "cannot create " + (out / "trials").string() + ": " + ec.message();
    return std::nullopt;
  }
  // Every trial's scenario first: a matrix value the schema refuses stops
  // the campaign before any trial has run, with every such error listed.
  std::string bad;
  for (const auto* t : mine) {
    const fs::path dir = out / "trials" / t->id;
    fs::remove_all(dir, ec);  // an earlier run's verdict must not be read as this one's
    fs::create_directories(dir, ec);
    std::string why;
    if (!write_trial_scenario(plan, *t, (dir / "scenario.yaml").string(), o.fixtures_dir, why))
      bad += why + (why.empty() || why.back() == '\n' ? "" : "\n");
  }
  if (!bad.empty()) {
    error = bad;
    return std::nullopt;
  }

  CampaignRun run;
  run.jobs = o.jobs > 0 ? o.jobs : default_jobs();
  run.summary.plan = plan.name;
  run.summary.digest = plan.digest;
  run.summary.trials_total = all.size();
  run.summary.shard_index = o.shard_index;
  run.summary.shard_count = o.shard_count;
  for (const auto& a : plan.matrix) run.summary.matrix_keys.push_back(a.key);

  struct Running {
    const TrialSpec* spec;
    Clock::time_point started;
  };
  std::map<pid_t, Running> running;
  std::map<size_t, TrialRecord> records;
  size_t next = 0, passed = 0, failed = 0, errors = 0;
  Progress progress(o.progress, mine.size());

  struct sigaction sa {}, old_int {}, old_term {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  g_stop_signal = 0;
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);

  const auto record = [&](const TrialSpec& spec, const std::string& failure, double wall_s) {
    TrialRecord r = read_trial(plan, spec, (out / "trials" / spec.id).string(), failure);
    if (r.wall_time_s == 0) r.wall_time_s = wall_s;
    (r.result == "pass" ? passed : r.result == "fail" ? failed : errors)++;
    records[spec.index] = std::move(r);
  };

  auto last_tick = Clock::now();
  progress.show(0, 0, 0, 0, 0, 0.0, true);
  while (records.size() < mine.size()) {
    while (g_stop_signal == 0 && running.size() < run.jobs && next < mine.size()) {
      const TrialSpec& t = *mine[next++];
      const fs::path dir = out / "trials" / t.id;
      std::vector<std::string> args = {o.rig_executable, "run", (dir / "scenario.yaml").string(),
                                       "--seed", std::to_string(t.seed), "--out", dir.string(),
                                       "--fixtures", o.fixtures_dir, "--quantum-us", std::to_string(o.quantum_us),
                                       "--save-camera-every",
                                       std::to_string(o.save_camera_every.value_or(plan.save_camera_every))};
      if (!o.firmware_dir.empty()) args.insert(args.end(), {"--firmware-dir", o.firmware_dir});
      args.insert(args.end(), o.trial_args.begin(), o.trial_args.end());
      const auto duration = o.duration_s ? o.duration_s : plan.duration_s;
      if (duration) {
        char d[32];
        std::snprintf(d, sizeof d, "%.6g", *duration);
        args.insert(args.end(), {"--duration-s", d});
      }
      std::string why;
      const pid_t pid = spawn(args, dir / "run.log", why);
      if (pid < 0) {
        record(t, why, 0.0);
        continue;
      }
      running[pid] = {&t, Clock::now()};
    }
    if (g_stop_signal != 0) {
      // Stop: end the running trials, record what never ran.
      for (const auto& [pid, r] : running) ::kill(pid, SIGTERM);
      for (auto& [pid, r] : running) {
        int status = 0;
        ::waitpid(pid, &status, 0);
        record(*r.spec, "interrupted (signal " + std::to_string(g_stop_signal) + ") while running: " + exit_text(status),
               since(r.started));
      }
      running.clear();
      for (; next < mine.size(); ++next)
        record(*mine[next], "not run: the campaign was interrupted", 0.0);
      run.interrupted = true;
      break;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Running r = running[pid];
      running.erase(pid);
      const fs::path dir = out / "trials" / r.spec->id;
      // Used only when the trial left no verdict (it could not start, or crashed).
      record(*r.spec, "lgmd-rig run " + exit_text(status) + "; its log ends: " + log_tail(dir / "run.log"),
             since(r.started));
      progress.show(records.size(), passed, failed, errors, running.size(), since(t0), true);
      continue;
    }
    if (pid < 0 && errno == ECHILD && running.empty() && next >= mine.size()) break;
    if (since(last_tick) >= 1.0) {
      last_tick = Clock::now();
      progress.show(records.size(), passed, failed, errors, running.size(), since(t0), false);
    }
    struct timespec nap {0, 50'000'000};  // the progress line's refresh, not simulated time
    ::nanosleep(&nap, nullptr);
  }
  progress.end();
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);

  for (auto& [index, r] : records) run.summary.trials.push_back(std::move(r));
  run.wall_s = since(t0);
  return run;
}

}  // namespace rig::campaign
