add_executable(output_tests output_file_test.cpp log_file_test.cpp)
target_link_libraries(output_tests PRIVATE rig_output rig_output_png GTest::gtest_main)
rig_warnings(output_tests)
gtest_discover_tests(output_tests PROPERTIES LABELS unit)
