// A firmware that probes what the rig handed it, for the process tests:
//   - writes "stdout says hello" on stdout (it must land in its own capture,
//     not in the rig's output);
//   - writes one line "fd N TARGET" on stderr for every descriptor it holds;
//   - with FORKING_FIRMWARE_PID_FILE set, forks a child that only waits,
//     writes that child's pid into the file and carries on (the child must
//     not outlive the rig however the rig ends).
// Then it idles until the board stops.
#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "hal/board.hpp"

int firmware_main(hal::Board& board) {
  std::printf("stdout says hello\n");
  std::fflush(stdout);
  if (DIR* d = opendir("/proc/self/fd")) {
    const int own = dirfd(d);
    while (const dirent* e = readdir(d)) {
      if (e->d_name[0] == '.') continue;
      const int fd = std::atoi(e->d_name);
      if (fd == own) continue;
      char link[64], target[512] = {};
      std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
      const ssize_t n = readlink(link, target, sizeof target - 1);
      std::fprintf(stderr, "fd %d %s\n", fd, n > 0 ? target : "?");
    }
    closedir(d);
  }
  if (const char* pid_file = std::getenv("FORKING_FIRMWARE_PID_FILE")) {
    const pid_t child = fork();
    if (child == 0) {
      for (;;) pause();
    }
    if (FILE* f = std::fopen(pid_file, "w")) {
      std::fprintf(f, "%d\n", static_cast<int>(child));
      std::fclose(f);
    }
  }
  hal::Clock& clock = board.clock();
  while (board.running()) clock.sleep_until_us(clock.now_us() + 1000);
  return 0;
}
