# hal_sensor_bus_can: a board's I2C, SPI and radio GPIO carried as sensor-bus
# transactions (protocols/sensor_bus.hpp) on one of its own CAN controllers,
# and its motor outputs reported there, behind a hal::Board that wraps the
# port's board (HilBoard). Portable (no OS, heap or exceptions): the board
# build links it into fc-firmware-hil.elf, the host build tests it.
add_library(hal_sensor_bus_can STATIC src/can_sensor_bus.cpp src/hil_board.cpp)
target_include_directories(hal_sensor_bus_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hal_sensor_bus_can PUBLIC hal protocols)
rig_firmware_flags(hal_sensor_bus_can)
