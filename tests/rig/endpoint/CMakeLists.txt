# rig/endpoint: the FC device endpoint's refusals (label unit) and its
# sensor-bus service on vcan0 (label socketcan: .ci/steps/30-socketcan.sh
# runs it inside User-Mode Linux).
add_executable(rig_endpoint_test fc_device_endpoint_test.cpp)
target_link_libraries(rig_endpoint_test PRIVATE rig_endpoint GTest::gtest_main util)
rig_warnings(rig_endpoint_test)
gtest_discover_tests(rig_endpoint_test PROPERTIES LABELS unit)

add_executable(rig_endpoint_socketcan_test fc_device_endpoint_vcan_test.cpp)
target_link_libraries(rig_endpoint_socketcan_test PRIVATE rig_endpoint protocols GTest::gtest_main util)
rig_warnings(rig_endpoint_socketcan_test)
gtest_discover_tests(rig_endpoint_socketcan_test PROPERTIES LABELS socketcan TIMEOUT 120)
