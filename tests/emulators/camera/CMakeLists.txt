add_executable(emulators_camera_test
  ov7670_test.cpp
  pixel_encoder_test.cpp
  stimulus_injector_test.cpp)
target_link_libraries(emulators_camera_test PRIVATE emulators_camera GTest::gtest_main)
rig_warnings(emulators_camera_test)
gtest_discover_tests(emulators_camera_test PROPERTIES LABELS unit)
