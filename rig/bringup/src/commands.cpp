#include "rig/bringup/commands.hpp"

namespace rig::bringup {

namespace {
volatile std::sig_atomic_t g_interrupted = 0;  // the one thing a signal handler may set
extern "C" void on_sigint(int) { g_interrupted = 1; }
}  // namespace

bool is_bringup_command(std::string_view name) {
  return name == "monitor" || name == "probe" || name == "replay-link";
}

const char* bringup_usage() {
  return "\nboard bring-up (docs/boards.md; options as shown):\n"
         "  monitor DEV --as detector|telemetry|console\n"
         "                           decode a device's frames live, one line each; counts at\n"
         "                           the end [--baud N] [--csv OUT] [--count N] [--seconds S]\n"
         "                           [--reconnect-s S]; exit 0 clean, 3 bad frames, 4 hung up\n"
         "  probe DEV                what talks on DEV, at which baud [--listen-ms MS];\n"
         "                           exit 10 detector, 11 telemetry, 12 console, 3 nothing\n"
         "  replay-link LOG DEV      play a link log's bytes into DEV at their recorded times\n"
         "                           [--from END] [--speed F] [--baud N] [--late-ms MS]\n";
}

int run_bringup_command(int argc, char** argv) {
  const std::string name = argc > 0 ? argv[0] : "";
  std::vector<std::string> args(argv + 1, argv + argc);
  CommandIo io;
  if (name == "monitor") {
    struct sigaction sa{};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    io.stop = &g_interrupted;
    return monitor_command(args, io);
  }
  if (name == "probe") return probe_command(args, io);
  if (name == "replay-link") return replay_link_command(args, io);
  std::fprintf(stderr, "lgmd-rig: '%s' is not a bring-up command\n", name.c_str());
  return exit_code::usage;
}

}  // namespace rig::bringup
