// A firmware that crashes at 1 ms of simulated time (SIGSEGV).
#include <csignal>

#include "hal/board.hpp"

int firmware_main(hal::Board& board) {
  board.clock().sleep_until_us(1000);
  // Dies by the signal itself, also when a sanitizer installed a SIGSEGV
  // handler that would report and exit instead.
  std::signal(SIGSEGV, SIG_DFL);
  std::raise(SIGSEGV);
  return 0;
}
