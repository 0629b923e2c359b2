add_executable(rig_trial_test verdict_test.cpp plots_test.cpp)
target_link_libraries(rig_trial_test PRIVATE rig_trial_report ${OpenCV_LIBS} GTest::gtest_main)
rig_warnings(rig_trial_test)
gtest_discover_tests(rig_trial_test PROPERTIES LABELS unit)
