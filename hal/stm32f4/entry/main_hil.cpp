// The port's main() for hardware-in-the-loop images (rig_board_image(...
// SENSOR_BUS_ON_CAN)): the board comes up as in main.cpp, then the firmware
// gets the HIL variant of it, whose sensor buses are sensor-bus transactions
// on CAN1 and whose motor outputs are also reported there
// (hal/sensor_bus_can/hil_board.hpp).
#include "hal/board.hpp"
#include "hal/sensor_bus_can/hil_board.hpp"
#include "hal/stm32f4/board.hpp"
#include "hal/stm32f4/board_config.hpp"
#include "hal/stm32f4/interrupts.hpp"
#include "hal/stm32f4/runtime.hpp"

int main() {
  static hal::stm32f4::Board board;
  hal::stm32f4::route_interrupts(board);
  hal::stm32f4::runtime::init();
  board.bring_up();
  hal::sensor_bus_can::HilConfig config;
  config.bitrate_bps = hal::stm32f4::config::kCanBitrate;
  static hal::sensor_bus_can::HilBoard hil(board, config);
  const int status = firmware_main(hil);
  hal::stm32f4::runtime::exit(status);
}
