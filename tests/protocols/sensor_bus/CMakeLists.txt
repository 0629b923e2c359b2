protocols_test(sensor_bus_test)
# BusReply mirrors emulators::bus::Reply; protocols may not include emulators,
# but its test may check the mirror at compile time.
set(_emulator_bus_include ${CMAKE_SOURCE_DIR}/emulators/bus/include)
protocols_test(sensor_bus_reply_mirror_test)
target_include_directories(sensor_bus_reply_mirror_test PRIVATE ${_emulator_bus_include})
