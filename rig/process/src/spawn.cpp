#include "spawn.hpp"

#include <fcntl.h>
#include <linux/close_range.h>
#include <sys/syscall.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rig::process {

void mark_all_close_on_exec(int from_fd) {
  // close_range(CLOSE_RANGE_CLOEXEC) since Linux 5.11; a loop otherwise.
  if (syscall(SYS_close_range, static_cast<unsigned>(from_fd), ~0u, CLOSE_RANGE_CLOEXEC) == 0) return;
  const long max_fd = sysconf(_SC_OPEN_MAX);
  for (long fd = from_fd; fd < (max_fd > 0 && max_fd < 1048576 ? max_fd : 65536); ++fd) {
    const int flags = fcntl(static_cast<int>(fd), F_GETFD);
    if (flags >= 0) fcntl(static_cast<int>(fd), F_SETFD, flags | FD_CLOEXEC);
  }
}

pid_t spawn_in_own_group(const std::vector<std::string>& argv, const std::vector<FdMapping>& fds,
                         int stderr_fd, std::string& error) {
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    return -1;
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t rig_pid = getpid();

  const pid_t pid = fork();
  if (pid < 0) {
    error = std::string("fork: ") + std::strerror(errno);
    close(report[0]);
    close(report[1]);
    return -1;
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != rig_pid) _exit(127);  // the rig died before the prctl
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    // Move sources out of the way first so that no dup2 clobbers another.
    int temp[32];
    const size_t n = fds.size() < 32 ? fds.size() : 32;
    for (size_t i = 0; i < n; ++i) temp[i] = fcntl(fds[i].parent_fd, F_DUPFD_CLOEXEC, 300);
    // Nothing else of the rig's reaches the firmware: every descriptor from
    // 3 up becomes close-on-exec (a log the rig opened without O_CLOEXEC
    // too); the dup2s below make only the mapped ones survive the exec.
    mark_all_close_on_exec(3);
    for (size_t i = 0; i < n; ++i) dup2(temp[i], fds[i].child_fd);
    // The firmware's stdout and stderr go to its own capture, never to the
    // rig's terminal or logs.
    if (stderr_fd >= 0) {
      dup2(stderr_fd, 1);
      dup2(stderr_fd, 2);
    }
    execv(args[0], args.data());
    const int e = errno;
    (void)!write(report[1], &e, sizeof e);
    _exit(127);
  }
  setpgid(pid, pid);  // also from the parent, so the group exists before we signal it
  close(report[1]);
  int child_errno = 0;
  ssize_t r;
  do r = read(report[0], &child_errno, sizeof child_errno);
  while (r < 0 && errno == EINTR);
  close(report[0]);
  if (r == static_cast<ssize_t>(sizeof child_errno)) {
    error = "cannot execute '" + argv[0] + "': " + std::strerror(child_errno);
    waitpid(pid, nullptr, 0);
    return -1;
  }
  return pid;
}

void read_output_tail(int fd, size_t keep_bytes, std::string& out) {
  struct stat st {};
  if (fstat(fd, &st) != 0 || st.st_size <= 0) return;
  const auto size = static_cast<size_t>(st.st_size);
  const size_t from = size > keep_bytes ? size - keep_bytes : 0;
  out.assign(size - from, '\0');
  const ssize_t r = pread(fd, out.data(), size - from, static_cast<off_t>(from));
  out.resize(r > 0 ? static_cast<size_t>(r) : 0);
}

}  // namespace rig::process
