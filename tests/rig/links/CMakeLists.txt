add_executable(rig_links_test
  line_timing_test.cpp
  fault_rates_test.cpp
  baud_sampler_test.cpp
  determinism_test.cpp
  link_log_test.cpp
  config_test.cpp
  real_time_clock_test.cpp
  byte_runs_test.cpp
  line_status_test.cpp
  golden_log_test.cpp)
target_link_libraries(rig_links_test PRIVATE rig_links GTest::gtest_main)
target_compile_definitions(rig_links_test PRIVATE RIG_LINKS_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
rig_warnings(rig_links_test)
gtest_discover_tests(rig_links_test TEST_PREFIX "links." PROPERTIES LABELS unit)

# Figures, not a test: `rig_links_bench` prints characters per host second.
if(RIG_BUILD_BENCHMARKS)
  add_executable(rig_links_bench link_model_bench.cpp)
  target_link_libraries(rig_links_bench PRIVATE rig_links benchmark::benchmark)
  rig_warnings(rig_links_bench)
endif()
