# rig/endpoint: the firmware endpoint interface the trial runs (host process,
# board image in an emulator, real board) and the Lockstep that waits on
# several at once.
add_library(rig_endpoint STATIC src/lockstep.cpp src/outcome.cpp src/device_endpoint.cpp
                         src/fc_device_endpoint.cpp)
target_include_directories(rig_endpoint PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rig_endpoint PUBLIC protocols rig_lockstep hal_host_port rig_device)
rig_warnings(rig_endpoint)
