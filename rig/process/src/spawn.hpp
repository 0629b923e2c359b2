#pragma once
// fork/exec of a firmware executable in its own process group, with chosen
// descriptors at chosen numbers and the rest closed on exec.
#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

namespace rig::process {

struct FdMapping {
  int parent_fd;
  int child_fd;
};

// Returns the child's pid (also its process group id), or -1 with error
// (including exec failure: missing or non-executable file).
pid_t spawn_in_own_group(const std::vector<std::string>& argv, const std::vector<FdMapping>& fds,
                         int stderr_fd, std::string& error);

}  // namespace rig::process
