# rig_device against PTY pairs (unit: no hardware needed) and, for the CAN
# interface check, vcan0 (label socketcan: .ci/steps/30-socketcan.sh).
add_executable(rig_device_test baud_test.cpp serial_port_test.cpp can_interface_test.cpp)
target_link_libraries(rig_device_test PRIVATE rig_device GTest::gtest_main)
rig_warnings(rig_device_test)
gtest_discover_tests(rig_device_test TEST_PREFIX "device." PROPERTIES LABELS unit)

add_executable(rig_device_socketcan_test can_interface_socketcan_test.cpp)
target_link_libraries(rig_device_socketcan_test PRIVATE rig_device GTest::gtest_main)
rig_warnings(rig_device_socketcan_test)
gtest_discover_tests(rig_device_socketcan_test TEST_PREFIX "device." PROPERTIES LABELS socketcan TIMEOUT 60)
