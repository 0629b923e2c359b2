add_executable(replay_tests test_replay.cpp lgmd_figure_test.cpp)
target_link_libraries(replay_tests PRIVATE replay_app stimgen GTest::gtest_main)
rig_warnings(replay_tests)
gtest_discover_tests(replay_tests PROPERTIES LABELS unit)
