add_executable(lockstep_test lockstep_test.cpp)
target_link_libraries(lockstep_test PRIVATE protocols GTest::gtest_main)
rig_warnings(lockstep_test)
gtest_discover_tests(lockstep_test PROPERTIES LABELS unit)
