add_executable(plot_tests test_plot.cpp)
target_link_libraries(plot_tests PRIVATE rig_plot GTest::gtest_main)
rig_warnings(plot_tests)
gtest_discover_tests(plot_tests PROPERTIES LABELS unit)
