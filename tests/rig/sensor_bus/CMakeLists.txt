add_executable(rig_sensor_bus_test
  test_targets.hpp
  sensor_bus_server_test.cpp
  malformed_frames_test.cpp
  device_faults_test.cpp
  candump_writer_test.cpp)
target_link_libraries(rig_sensor_bus_test PRIVATE rig_sensor_bus GTest::gtest_main)
rig_warnings(rig_sensor_bus_test)
gtest_discover_tests(rig_sensor_bus_test TEST_PREFIX "sensor_bus." PROPERTIES LABELS unit)
