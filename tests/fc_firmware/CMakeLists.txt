# Unit and closed-loop tests of fc_firmware, mirroring its folders. The
# drivers run against the register-level emulators in-process (test_support).
file(GLOB_RECURSE _fc_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB_RECURSE _fc_test_helpers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/helpers/*.cpp)
add_executable(fc_firmware_tests ${_fc_test_sources} ${_fc_test_helpers})
target_include_directories(fc_firmware_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fc_firmware_tests PRIVATE
  fc_app fc_core test_support
  emulator_mpu6050 emulator_px4flow emulator_ranger emulator_nrf24l01 emulator_esc_motor
  GTest::gtest_main)
rig_warnings(fc_firmware_tests)
gtest_discover_tests(fc_firmware_tests PROPERTIES LABELS unit)
