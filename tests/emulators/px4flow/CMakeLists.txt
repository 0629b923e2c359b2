# Tests of the px4flow emulator's own behaviour (the FC drivers' tests exercise it too).
add_executable(emulator_px4flow_tests px4flow_emulator_test.cpp)
target_link_libraries(emulator_px4flow_tests PRIVATE emulator_px4flow GTest::gtest_main)
rig_warnings(emulator_px4flow_tests)
gtest_discover_tests(emulator_px4flow_tests PROPERTIES LABELS unit)
