# rig/process: starting host firmware processes with their PTYs, buses and
# camera shm, and running them in lockstep (docs/lockstep.md).
add_library(rig_process STATIC
  src/pty_pair.cpp
  src/child_guard.cpp
  src/spawn.cpp
  src/usart_ptys.cpp
  src/camera_writer.cpp
  src/process_cpu.cpp
  src/firmware_process.cpp
  src/free_running_process.cpp)
target_include_directories(rig_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rig_process PUBLIC protocols rig_lockstep rig_endpoint hal_host_port PRIVATE util rt)
rig_warnings(rig_process)
