# Ultrasonic ranger emulator: a Devantech SRF02 on I2C (address 0x70) + its
# physical face (true range in metres), noise and fault knobs.
add_library(emulator_ranger STATIC src/srf02_emulator.cpp)
target_include_directories(emulator_ranger PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(emulator_ranger PUBLIC emulators_bus)
rig_warnings(emulator_ranger)
