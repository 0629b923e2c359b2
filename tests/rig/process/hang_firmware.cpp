// A firmware that stops answering: after 1 ms it spins without ever
// sleeping, so simulated time never moves again and no Done is sent.
#include "hal/board.hpp"

int firmware_main(hal::Board& board) {
  board.clock().sleep_until_us(1000);
  volatile uint64_t spins = 0;
  for (;;) spins = spins + 1;
}
