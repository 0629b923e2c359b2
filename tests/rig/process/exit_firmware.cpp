// A firmware that gives up at 0.5 ms of simulated time with status 7.
#include "hal/board.hpp"

int firmware_main(hal::Board& board) {
  board.clock().sleep_until_us(500);
  return 7;
}
