# PX4Flow optic-flow sensor emulator: I2C frames (0x00 and integral 0x16) +
# physical face (body velocity, angular rate, height, texture quality).
add_library(emulator_px4flow STATIC src/px4flow_emulator.cpp)
target_include_directories(emulator_px4flow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(emulator_px4flow PUBLIC emulators_bus)
rig_warnings(emulator_px4flow)
