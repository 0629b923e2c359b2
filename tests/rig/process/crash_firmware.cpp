// A firmware that crashes at 1 ms of simulated time (SIGSEGV).
#include <csignal>

#include "hal/board.hpp"

int firmware_main(hal::Board& board) {
  board.clock().sleep_until_us(1000);
  std::raise(SIGSEGV);
  return 0;
}
