# MPU6050 IMU emulator: I2C register face + physical face (specific force,
# angular rate, temperature in SI units), noise, bias and fault knobs.
add_library(emulator_mpu6050 STATIC src/mpu6050_emulator.cpp)
target_include_directories(emulator_mpu6050 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(emulator_mpu6050 PUBLIC emulators_bus)
rig_warnings(emulator_mpu6050)
