# Tests of the ranger emulator's own behaviour (the FC drivers' tests exercise it too).
add_executable(emulator_ranger_tests ranger_emulator_test.cpp)
target_link_libraries(emulator_ranger_tests PRIVATE emulator_ranger GTest::gtest_main)
rig_warnings(emulator_ranger_tests)
gtest_discover_tests(emulator_ranger_tests PROPERTIES LABELS unit)
