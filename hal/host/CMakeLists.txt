# hal/host: the host port. hal_host_port holds the peripherals (PTY UARTs,
# SocketCAN and rig-internal CAN, sensor-bus I2C/SPI/GPIO, camera shm, the
# lockstep clock); hal_host adds main(), so a firmware executable that links
# hal_host is a complete host build (docs/lockstep.md).
add_library(hal_host_port STATIC
  src/command_line.cpp
  src/wall_clock.cpp
  src/tty_io.cpp
  src/seqpacket_io.cpp
  src/socketcan_link.cpp
  src/channel.cpp
  src/fd_can_link.cpp
  src/host_clock.cpp
  src/pty_uart.cpp
  src/host_can.cpp
  src/sensor_bus_master.cpp
  src/host_gpio.cpp
  src/shm_map.cpp
  src/camera_shm_port.cpp
  src/host_board.cpp)
target_include_directories(hal_host_port PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hal_host_port PUBLIC hal protocols PRIVATE rt)
rig_warnings(hal_host_port)

add_library(hal_host STATIC src/main.cpp)
target_link_libraries(hal_host PUBLIC hal_host_port)
rig_warnings(hal_host)
