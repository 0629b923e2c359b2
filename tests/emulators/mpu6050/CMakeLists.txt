# Tests of the mpu6050 emulator's own behaviour (the FC drivers' tests exercise it too).
add_executable(emulator_mpu6050_tests mpu6050_emulator_test.cpp)
target_link_libraries(emulator_mpu6050_tests PRIVATE emulator_mpu6050 GTest::gtest_main)
rig_warnings(emulator_mpu6050_tests)
gtest_discover_tests(emulator_mpu6050_tests PROPERTIES LABELS unit)
