# test_support: in-process adapters that connect firmware (HAL interfaces) to
# emulators (bus targets) without processes, for unit and closed-loop tests.
# Users link test_support by name; CMake resolves the name when it generates,
# so the order in which tests/ adds its subfolders does not matter.
add_library(test_support STATIC
  src/sim_clock.cpp
  src/i2c_over_bus.cpp
  src/spi_over_target.cpp
  src/fake_uart.cpp
  src/fake_board.cpp)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(test_support PUBLIC hal emulators_bus)
rig_warnings(test_support)
