# Tests of the nrf24l01 emulator's own behaviour (the FC drivers' tests exercise it too).
add_executable(emulator_nrf24l01_tests nrf24l01_emulator_test.cpp)
target_link_libraries(emulator_nrf24l01_tests PRIVATE emulator_nrf24l01 GTest::gtest_main)
rig_warnings(emulator_nrf24l01_tests)
gtest_discover_tests(emulator_nrf24l01_tests PROPERTIES LABELS unit)
