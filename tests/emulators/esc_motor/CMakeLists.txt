# Tests of the esc_motor emulator's own behaviour (the FC drivers' tests exercise it too).
add_executable(emulator_esc_motor_tests esc_motor_emulator_test.cpp)
target_link_libraries(emulator_esc_motor_tests PRIVATE emulator_esc_motor GTest::gtest_main)
rig_warnings(emulator_esc_motor_tests)
gtest_discover_tests(emulator_esc_motor_tests PROPERTIES LABELS unit)
