// The host port's entry point: command line -> HostBoard -> firmware_main.
#include <csignal>
#include <cstdio>
#include <string_view>
#include <vector>

#include "hal/host/host_board.hpp"
#include "wall_clock.hpp"

namespace {
void on_stop_signal(int) { hal::host::request_stop(); }
}  // namespace

int main(int argc, char** argv) {
  // A closed PTY or socket must show up as an error return, not kill us.
  std::signal(SIGPIPE, SIG_IGN);
  const char* name = argc > 0 ? argv[0] : "firmware";
  std::vector<std::string_view> args(argv + 1, argv + argc);
  const hal::host::ParseResult parsed = hal::host::parse_command_line(args);
  if (!parsed.ok) {
    std::fprintf(stderr, "%s: %s\n", name, parsed.error.c_str());
    return 2;
  }
  if (parsed.config.lockstep_fd < 0) {
    // Free-running: a stop signal ends the firmware's loop (running() false)
    // so that it returns and exits with its status, as after Shutdown.
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGTERM, &sa, nullptr);
    sigaction(SIGINT, &sa, nullptr);
  }
  std::string error;
  auto board = hal::host::HostBoard::create(parsed.config, error);
  if (!board) {
    std::fprintf(stderr, "%s: %s\n", name, error.c_str());
    return 2;
  }
  if (!board->start()) return board->finish(0);
  const int status = firmware_main(*board);
  return board->finish(status);
}
