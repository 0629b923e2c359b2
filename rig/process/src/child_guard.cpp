#include "rig/process/child_guard.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <mutex>


namespace rig::process {
namespace {

constexpr int kMaxChildren = 64;
std::atomic<pid_t> g_groups[kMaxChildren];
std::atomic<bool> g_installed{false};
struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

std::atomic<volatile sig_atomic_t*> g_interrupt_sink{nullptr};

void on_termination(int sig) {
  if (volatile sig_atomic_t* sink = g_interrupt_sink.load(); sink != nullptr && *sink == 0) {
    *sink = sig;  // the owner winds down; a second signal ends it at once
    return;
  }
  kill_all_child_groups();
  const struct sigaction& prev = sig == SIGINT ? g_previous_int : g_previous_term;
  if (prev.sa_handler != SIG_DFL && prev.sa_handler != SIG_IGN && !(prev.sa_flags & SA_SIGINFO)) {
    prev.sa_handler(sig);
    return;
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

// The write end of the group reaper's pipe (-1 before it is started).
std::atomic<int> g_reaper_fd{-1};
std::once_flag g_reaper_once;

// The reaper: reads +pgid (registered) and -pgid (unregistered) as int32s
// until end of file, then SIGKILLs every group still registered. Only
// async-signal-safe calls: it runs in a fork of a threaded process.
[[noreturn]] void run_reaper(int read_fd) {
  pid_t groups[kMaxChildren] = {};
  for (;;) {
    int32_t msg = 0;
    size_t got = 0;
    while (got < sizeof msg) {
      const ssize_t n = read(read_fd, reinterpret_cast<char*>(&msg) + got, sizeof msg - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        for (const pid_t g : groups)
          if (g > 0) kill(-g, SIGKILL);
        _exit(0);
      }
      got += static_cast<size_t>(n);
    }
    const pid_t g = msg > 0 ? msg : -msg;
    for (pid_t& slot : groups) {
      if (msg > 0 && slot == 0) {
        slot = g;
        break;
      }
      if (msg < 0 && slot == g) {
        slot = 0;
        break;
      }
    }
  }
}

void start_reaper() {
  int p[2];
  if (pipe2(p, O_CLOEXEC) != 0) return;  // no reaper: PDEATHSIG still covers the children
  const pid_t pid = fork();
  if (pid < 0) {
    close(p[0]);
    close(p[1]);
    return;
  }
  if (pid == 0) {
    // Ctrl-C reaches the whole terminal group: the reaper waits for the rig
    // to be gone rather than dying first.
    signal(SIGINT, SIG_IGN);
    signal(SIGTERM, SIG_IGN);
    signal(SIGHUP, SIG_IGN);
    signal(SIGPIPE, SIG_IGN);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    // Hold nothing of the rig's but the read end (its logs, its terminal).
    const int null_fd = open("/dev/null", O_RDWR);
    if (null_fd >= 0)
      for (int fd = 0; fd < 3; ++fd) dup2(null_fd, fd);
    const int keep = fcntl(p[0], F_DUPFD, 3);
    if (keep != 3) {
      dup2(keep, 3);
    }
    if (syscall(SYS_close_range, 4u, ~0u, 0u) != 0)
      for (int fd = 4; fd < 65536; ++fd) close(fd);
    run_reaper(3);
  }
  close(p[0]);
  g_reaper_fd.store(p[1]);
}

void tell_reaper(int32_t msg) {
  const int fd = g_reaper_fd.load();
  if (fd < 0) return;
  ssize_t n;
  do n = write(fd, &msg, sizeof msg);
  while (n < 0 && errno == EINTR);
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

void set_interrupt_sink(volatile sig_atomic_t* sink) { g_interrupt_sink.store(sink); }

void register_child_group(pid_t pgid) {
  std::call_once(g_reaper_once, start_reaper);
  tell_reaper(static_cast<int32_t>(pgid));
  for (auto& slot : g_groups) {
    pid_t empty = 0;
    if (slot.compare_exchange_strong(empty, pgid)) return;
  }
}

void unregister_child_group(pid_t pgid) {
  tell_reaper(-static_cast<int32_t>(pgid));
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
