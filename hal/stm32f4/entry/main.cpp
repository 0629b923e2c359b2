// The port's main(): the board comes up, then the firmware runs.
#include "hal/board.hpp"
#include "hal/stm32f4/board.hpp"
#include "hal/stm32f4/interrupts.hpp"
#include "hal/stm32f4/runtime.hpp"

int main() {
  static hal::stm32f4::Board board;
  hal::stm32f4::route_interrupts(board);
  hal::stm32f4::runtime::init();
  board.bring_up();
  const int status = firmware_main(board);
  hal::stm32f4::runtime::exit(status);
}
