add_executable(rig_links_test
  line_timing_test.cpp
  fault_rates_test.cpp
  baud_sampler_test.cpp
  determinism_test.cpp
  link_log_test.cpp
  config_test.cpp
  real_time_clock_test.cpp
  byte_runs_test.cpp)
target_link_libraries(rig_links_test PRIVATE rig_links GTest::gtest_main)
rig_warnings(rig_links_test)
gtest_discover_tests(rig_links_test PROPERTIES LABELS unit)

# Figures, not a test: `rig_links_bench` prints characters per host second.
if(RIG_BUILD_BENCHMARKS AND TARGET benchmark::benchmark)
  add_executable(rig_links_bench link_model_bench.cpp)
  target_link_libraries(rig_links_bench PRIVATE rig_links benchmark::benchmark)
  rig_warnings(rig_links_bench)
endif()
