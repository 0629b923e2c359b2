# The bring-up commands against PTY pairs whose master side a writer thread
# drives with real encoded frames (protocols' encoders), clean and faulty.
add_executable(rig_bringup_test stream_monitor_test.cpp commands_test.cpp)
target_link_libraries(rig_bringup_test PRIVATE rig_bringup GTest::gtest_main)
rig_warnings(rig_bringup_test)
gtest_discover_tests(rig_bringup_test TEST_PREFIX "bringup." PROPERTIES LABELS unit TIMEOUT 60)

# The same commands through lgmd-rig itself: dispatch and exit status.
add_test(NAME bringup.lgmd_rig_dispatch
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lgmd_rig_dispatch_test.sh $<TARGET_FILE:lgmd-rig>)
set_tests_properties(bringup.lgmd_rig_dispatch PROPERTIES LABELS unit TIMEOUT 60)
