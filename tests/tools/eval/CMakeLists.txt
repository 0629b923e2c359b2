add_executable(eval_tests test_eval.cpp)
target_link_libraries(eval_tests PRIVATE lgmd_eval GTest::gtest_main)
rig_warnings(eval_tests)
gtest_discover_tests(eval_tests PROPERTIES LABELS unit)
