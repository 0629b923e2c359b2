#pragma once
// No firmware process outlives the rig: every child runs in its own process
// group, registered here; SIGINT/SIGTERM to the rig kill every registered
// group before the rig's previous handler (or the default action) runs, and
// each child asks the kernel to SIGKILL it if the rig dies (PR_SET_PDEATHSIG).
//
// PR_SET_PDEATHSIG reaches only the rig's own children, not a process a
// firmware forks. For those, the first registration starts a group reaper:
// a small process forked from the rig that holds the read end of a pipe and
// learns each group as it is registered. However the rig ends (SIGKILL
// included) the pipe's write end closes with it; the reaper then SIGKILLs
// every group still registered and exits. (A process that leaves its
// group with setsid/setpgid escapes this; a firmware has no reason to.)
//
// The registry is process-global because a signal handler can reach nothing
// else; it is a fixed array of atomics, safe to touch from the handler.
#include <signal.h>
#include <sys/types.h>

namespace rig::process {

void install_termination_handlers();  // idempotent
void register_child_group(pid_t pgid);
void unregister_child_group(pid_t pgid);
// Kills every registered group (SIGKILL); for the rig's own error paths.
void kill_all_child_groups();

// While an interrupt sink is set, a first SIGINT or SIGTERM only stores its
// number there (the owner ends its firmware itself, after writing what it
// has); a second one, or any while no sink is set, kills every group and
// takes the previous handler or the default action as above. nullptr
// clears it. The sink must outlive its registration.
void set_interrupt_sink(volatile sig_atomic_t* sink);

}  // namespace rig::process
