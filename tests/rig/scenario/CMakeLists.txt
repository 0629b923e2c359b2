add_executable(rig_scenario_test load_test.cpp sensor_faults_test.cpp process_faults_test.cpp bus_faults_test.cpp
               yaml_fields_test.cpp)
target_link_libraries(rig_scenario_test PRIVATE rig_scenario detector_flight_params GTest::gtest_main)
rig_warnings(rig_scenario_test)
gtest_discover_tests(rig_scenario_test PROPERTIES LABELS unit)

# Every shipped scenario passes the schema (a broken fixture fails CI, not a trial).
file(GLOB _shipped_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fixtures/scenarios/*.yaml)
add_test(NAME fixtures_scenarios_check COMMAND lgmd-rig check ${_shipped_scenarios})
set_tests_properties(fixtures_scenarios_check PROPERTIES LABELS unit)
