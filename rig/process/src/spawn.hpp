#pragma once
// fork/exec of a firmware executable in its own process group, with chosen
// descriptors at chosen numbers and the rest closed on exec.
#include <sys/types.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace rig::process {

struct FdMapping {
  int parent_fd;
  int child_fd;
};

// Returns the child's pid (also its process group id), or -1 with error
// (including exec failure: missing or non-executable file). The child gets
// only the `fds` (and 0, 1, 2): every other descriptor is closed on exec,
// whether or not the rig opened it close-on-exec. stdout and stderr both go
// to `stderr_fd` when it is given.
pid_t spawn_in_own_group(const std::vector<std::string>& argv, const std::vector<FdMapping>& fds,
                         int stderr_fd, std::string& error);

// The last keep_bytes of what a child wrote to `fd` (the memfd given as
// stderr_fd above) into out; out is left as it was while nothing is there.
void read_output_tail(int fd, size_t keep_bytes, std::string& out);

// Sets FD_CLOEXEC on every descriptor >= from_fd. Async-signal-safe (for
// the child between fork and exec).
void mark_all_close_on_exec(int from_fd);

}  // namespace rig::process
