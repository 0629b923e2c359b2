#include "rig/process/child_guard.hpp"

#include <signal.h>

#include <atomic>
#include <cstring>

namespace rig::process {
namespace {

constexpr int kMaxChildren = 64;
std::atomic<pid_t> g_groups[kMaxChildren];
std::atomic<bool> g_installed{false};
struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

void on_termination(int sig) {
  kill_all_child_groups();
  const struct sigaction& prev = sig == SIGINT ? g_previous_int : g_previous_term;
  if (prev.sa_handler != SIG_DFL && prev.sa_handler != SIG_IGN && !(prev.sa_flags & SA_SIGINFO)) {
    prev.sa_handler(sig);
    return;
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

}  // namespace

void install_termination_handlers() {
  bool expected = false;
  if (!g_installed.compare_exchange_strong(expected, true)) return;
  struct sigaction sa {};
  sa.sa_handler = on_termination;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_previous_int);
  sigaction(SIGTERM, &sa, &g_previous_term);
}

void register_child_group(pid_t pgid) {
  for (auto& slot : g_groups) {
    pid_t empty = 0;
    if (slot.compare_exchange_strong(empty, pgid)) return;
  }
}

void unregister_child_group(pid_t pgid) {
  for (auto& slot : g_groups) {
    pid_t want = pgid;
    if (slot.compare_exchange_strong(want, 0)) return;
  }
}

void kill_all_child_groups() {
  for (auto& slot : g_groups) {
    const pid_t pgid = slot.load();
    if (pgid > 0) kill(-pgid, SIGKILL);
  }
}

}  // namespace rig::process
