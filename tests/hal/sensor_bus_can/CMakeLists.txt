# hal/sensor_bus_can (the HIL board's sensor bus on its own CAN controller)
# against the rig's sensor-bus server through an in-process CAN bus.
add_executable(hil_board_tests hil_board_test.cpp)
target_link_libraries(hil_board_tests PRIVATE hal_sensor_bus_can rig_sensor_bus emulator_mpu6050
                      GTest::gtest_main)
target_include_directories(hil_board_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/protocols/common)
target_compile_definitions(hil_board_tests PRIVATE RIG_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/fixtures/golden")
rig_warnings(hil_board_tests)
# The code under test is built without RTTI (board rules, rig_firmware_flags),
# so it has no type_info for UBSan's vptr check to compare against: in a
# sanitizer build that check would not link. Every other check stays on.
target_compile_options(hil_board_tests PRIVATE -fno-sanitize=vptr)
gtest_discover_tests(hil_board_tests PROPERTIES LABELS unit)
