# fc_firmware: the flight-controller firmware (docs/fc_firmware.md).
#   fc_core        portable library: drivers, estimator, control, mixer, mission,
#                  detector command handling, failsafe, telemetry, scheduler.
#                  Builds for the board (no exceptions, RTTI or heap).
#   fc_app         the entry point firmware_main(hal::Board&) (app/), so that
#                  tests can run the whole firmware on a fake board in-process.
#   fc-firmware    host executable (links hal_host, the host port: docs/lockstep.md)
#   fc-firmware.elf  board image (rig_board_image from hal/stm32f4: docs/board.md)
#   fc-firmware-hil.elf  the board image with its sensor buses on CAN1 (HIL)
file(GLOB_RECURSE _fc_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fc_core STATIC ${_fc_core_sources})
target_include_directories(fc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fc_core PUBLIC hal protocols)
rig_firmware_flags(fc_core)

add_library(fc_app STATIC ${CMAKE_CURRENT_SOURCE_DIR}/app/firmware_main.cpp)
target_link_libraries(fc_app PUBLIC fc_core)
rig_firmware_flags(fc_app)

if(RIG_BOARD_BUILD)
  rig_board_image(fc-firmware.elf)
  target_link_libraries(fc-firmware.elf PRIVATE fc_app)
  # The same firmware for hardware-in-the-loop: its sensors over CAN1 on the
  # sensor bus, its motor outputs reported there (docs/board.md, "The HIL image").
  rig_board_image(fc-firmware-hil.elf SENSOR_BUS_ON_CAN)
  target_link_libraries(fc-firmware-hil.elf PRIVATE fc_app)
elseif(NOT RIG_FUZZ)
  # The port owns main(); the executable is the port plus this firmware.
  add_executable(fc-firmware ${CMAKE_CURRENT_SOURCE_DIR}/app/firmware_main.cpp)
  target_link_libraries(fc-firmware PRIVATE fc_core hal_host)
  rig_warnings(fc-firmware)
endif()
