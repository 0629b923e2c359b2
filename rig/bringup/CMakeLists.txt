# rig_bringup: the board bring-up tools behind `lgmd-rig monitor`, `probe`
# and `replay-link`: decode what a serial device says, find its baud, play a
# recorded link into it. One file per command; stream_monitor is the pure
# decoding they share (no I/O).
add_library(rig_bringup STATIC
  src/stream_monitor.cpp
  src/commands.cpp
  src/monitor_command.cpp
  src/probe_command.cpp
  src/replay_link_command.cpp)
target_include_directories(rig_bringup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rig_bringup PUBLIC protocols rig_device rig_links rig_telemetry_out)
rig_warnings(rig_bringup)
