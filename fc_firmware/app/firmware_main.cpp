// The flight controller's entry point: the port (hal/host or hal/stm32f4)
// calls it with its board. Parameters and mission are the built-in defaults
// (fc/params.hpp, fc/mission/mission.hpp).
#include "fc/flight_controller.hpp"
#include "fc/mission/mission.hpp"
#include "fc/params.hpp"
#include "hal/board.hpp"

int firmware_main(hal::Board& board) {
  static const fc::Params params{};
  // static: a few kilobytes that should not live on the board's small stack
  // (no heap in firmware). One controller per process.
  static fc::FlightController controller(board, params, fc::mission::forward_flight_mission(params));
  controller.init();
  while (board.running()) controller.cycle();
  return 0;
}
