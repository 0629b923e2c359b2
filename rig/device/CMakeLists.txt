# rig_device: real devices on the host: serial ports (a USB-serial adapter,
# a board's tty, or a PTY slave standing in for one) and the check that a
# SocketCAN interface is there, up and not bus-off. POSIX I/O only; what the
# bytes mean is protocols' job, when they move is the caller's.
add_library(rig_device STATIC
  src/baud.cpp
  src/serial_port.cpp
  src/can_interface.cpp)
target_include_directories(rig_device PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
rig_warnings(rig_device)
