# hal: the interfaces firmware is written against (include/hal) and one
# library per port. A firmware picks its port by the target it links:
#   hal_host     - host processes driven by the rig (hal/host)
#   hal_stm32f4  - the STM32F407 registers (hal/stm32f4, board build only)
add_library(hal INTERFACE)
target_include_directories(hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hal INTERFACE protocols)
add_subdirectory(sensor_bus_can)

if(RIG_BOARD_BUILD)
  add_subdirectory(stm32f4)
elseif(NOT RIG_FUZZ)
  add_subdirectory(host)
endif()
