# Tests of rig/world: dynamics, contacts, clearance, intruders, determinism,
# the vehicle file loader. All fast and self-contained.
add_executable(rig_world_test
  world_dynamics_test.cpp
  world_contacts_test.cpp
  world_clearance_test.cpp
  world_intruder_test.cpp
  world_determinism_test.cpp
  vehicle_params_file_test.cpp
  world_spec_test.cpp)
target_link_libraries(rig_world_test PRIVATE rig_world GTest::gtest_main)
target_compile_definitions(rig_world_test PRIVATE
  RIG_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures")
rig_warnings(rig_world_test)
gtest_discover_tests(rig_world_test PROPERTIES LABELS unit)

# Prints the cost of one physics step: build/bin/rig-world-bench
if(RIG_BUILD_BENCHMARKS)
  add_executable(rig-world-bench world_bench.cpp)
  target_link_libraries(rig-world-bench PRIVATE rig_world benchmark::benchmark)
  rig_warnings(rig-world-bench)
endif()
