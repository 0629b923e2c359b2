# Tests of the HAL ports, mirroring hal/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/host/CMakeLists.txt AND TARGET hal_host_port)
  add_subdirectory(host)
endif()
