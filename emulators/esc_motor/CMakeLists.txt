# ESC + brushless motor + propeller: PWM pulse -> rotor speed (first-order
# lag) -> thrust and reaction torque. Parameters in one table.
add_library(emulator_esc_motor STATIC src/esc_motor.cpp)
target_include_directories(emulator_esc_motor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
rig_warnings(emulator_esc_motor)
