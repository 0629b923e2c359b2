// Board fault firmware: executes an undefined instruction. The port's fault
// handler must end the run with its fatal status (70 under semihosting) and a
// message naming the fault, never hang; tests/board/run-qemu-smoke.sh checks it.
#include <cstdio>

#include "hal/board.hpp"

int firmware_main(hal::Board& board) {
  (void)board;
  std::printf("board-fault: executing an undefined instruction\n");
  std::fflush(stdout);
  asm volatile("udf #0");
  std::printf("board-fault: still running after the fault\n");
  return 0;
}
