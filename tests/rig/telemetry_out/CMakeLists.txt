# The MAVLink stream: encoder and ENU -> NED in C++ (unit), and the frames
# decoded by an independent library, node-mavlink from the npm registry,
# installed into the build folder by the test (label mavlink; needs node,
# npm and the registry the first time).
add_executable(rig_telemetry_out_test mavlink_stream_test.cpp telemetry_csv_test.cpp)
target_link_libraries(rig_telemetry_out_test PRIVATE rig_telemetry_out GTest::gtest_main)
rig_warnings(rig_telemetry_out_test)
gtest_discover_tests(rig_telemetry_out_test TEST_PREFIX "telemetry_out." PROPERTIES LABELS unit)

add_executable(mavlink_sample mavlink_sample.cpp)
target_link_libraries(mavlink_sample PRIVATE rig_telemetry_out)
rig_warnings(mavlink_sample)
add_test(NAME telemetry_out.mavlink_decodes_with_node_mavlink
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_decode_test.sh ${CMAKE_BINARY_DIR}/npm/mavlink
                 ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_decode_test.cjs $<TARGET_FILE:mavlink_sample>)
set_tests_properties(telemetry_out.mavlink_decodes_with_node_mavlink PROPERTIES LABELS "mavlink" TIMEOUT 300)

# A whole trial's live stream (lgmd-rig run --mavlink-udp) through the same
# decoder. Both install into one folder: they must not run at once.
add_test(NAME telemetry_out.trial_stream_decodes_with_node_mavlink
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_decode_test.sh ${CMAKE_BINARY_DIR}/npm/mavlink
                 ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_trial_decode_test.cjs $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/trial_stream)
set_tests_properties(telemetry_out.trial_stream_decodes_with_node_mavlink PROPERTIES LABELS "mavlink;trial"
                     TIMEOUT 600 RESOURCE_LOCK npm_mavlink)
set_tests_properties(telemetry_out.mavlink_decodes_with_node_mavlink PROPERTIES RESOURCE_LOCK npm_mavlink)
