#pragma once
// CPU time a live process has used (user + system), from /proc/PID/stat.
#include <sys/types.h>

namespace rig::process {

// Seconds; 0 when the process is gone or /proc cannot be read.
double process_cpu_s(pid_t pid);

}  // namespace rig::process
