add_executable(stimgen_tests test_stimgen.cpp)
target_link_libraries(stimgen_tests PRIVATE stimgen GTest::gtest_main)
rig_warnings(stimgen_tests)
gtest_discover_tests(stimgen_tests PROPERTIES LABELS unit)
