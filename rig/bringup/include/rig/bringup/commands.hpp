#pragma once
// The bring-up subcommands of lgmd-rig (docs/boards.md):
//
//   monitor DEV --as detector|telemetry|console [--baud N] [--csv OUT]
//           [--count N] [--seconds S] [--reconnect-s S]
//   probe DEV [--listen-ms MS]
//   replay-link LOG DEV [--from END] [--speed F] [--baud N] [--late-ms MS]
//
// Exit status:
//   monitor      0 stopped (count, seconds, end of a FIFO, SIGINT) with no
//                bad frames; 3 bad frames were counted; 4 the device hung up
//                (or failed) and did not come back within --reconnect-s (a
//                FIFO's writer closing is its end, not a hang-up); 1 the device
//                could not be opened; 2 bad command line
//   probe        10 a detector link (results/heartbeats) found; 11 FC
//                telemetry frames; 12 FC console text; 3 nothing recognised
//                at any baud; 1 the device could not be opened or hung up;
//                2 bad command line
//   replay-link  0 every byte written (late bytes are reported, not failed);
//                1 the log or device could not be opened, or the device hung
//                up mid-replay; 2 bad command line or a bad log line
#include <csignal>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace rig::bringup {

// Where a command writes, and the flag SIGINT sets (monitor stops on it and
// still prints its counts).
struct CommandIo {
  std::FILE* out = stdout;
  std::FILE* err = stderr;
  const volatile std::sig_atomic_t* stop = nullptr;
};

namespace exit_code {
constexpr int ok = 0;
constexpr int failed = 1;
constexpr int usage = 2;
constexpr int bad_frames = 3;    // monitor
constexpr int nothing_found = 3; // probe
constexpr int hung_up = 4;       // monitor
constexpr int found_detector = 10;
constexpr int found_telemetry = 11;
constexpr int found_console = 12;
}  // namespace exit_code

bool is_bringup_command(std::string_view name);
// The usage lines lgmd-rig --help shows for these commands.
const char* bringup_usage();

// args are the words after the command's name.
int monitor_command(const std::vector<std::string>& args, const CommandIo& io);
int probe_command(const std::vector<std::string>& args, const CommandIo& io);
int replay_link_command(const std::vector<std::string>& args, const CommandIo& io);

// lgmd-rig's dispatch: argv[0] is the command's name. Installs the SIGINT
// handler for monitor.
int run_bringup_command(int argc, char** argv);

}  // namespace rig::bringup
