# rig/scenario: the trial description format (YAML) and its schema checks.
find_package(yaml-cpp REQUIRED)
add_library(rig_scenario STATIC src/yaml_fields.cpp src/load.cpp src/sensor_faults.cpp src/process_faults.cpp src/bus_faults.cpp)
target_include_directories(rig_scenario PUBLIC include)
target_link_libraries(rig_scenario PUBLIC protocols lgmd PRIVATE yaml-cpp yaml_input lgmd_params_yaml detector_flight_params)
rig_warnings(rig_scenario)

if(RIG_FUZZ)
  rig_fuzz_instrument(rig_scenario)
  rig_fuzzer(fuzz_scenario fuzz/fuzz_scenario.cpp rig_scenario)
  target_compile_definitions(fuzz_scenario PRIVATE RIG_FUZZ_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures")
endif()
