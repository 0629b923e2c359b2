add_executable(rig_campaign_test plan_test.cpp derived_scenario_test.cpp summary_test.cpp)
target_link_libraries(rig_campaign_test PRIVATE rig_campaign GTest::gtest_main)
target_compile_definitions(rig_campaign_test PRIVATE
  RIG_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures")
rig_warnings(rig_campaign_test)
# ShippedPlan.Loads needs RIG_PLAN: it runs once per shipped plan below, not
# as a discovered test (which could only skip).
gtest_discover_tests(rig_campaign_test TEST_FILTER "-ShippedPlan.*" PROPERTIES LABELS unit)

# Every shipped plan loads (a broken plan fails CI, not a campaign).
file(GLOB _shipped_plans CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fixtures/campaigns/*.yaml)
foreach(plan IN LISTS _shipped_plans)
  get_filename_component(_name ${plan} NAME_WE)
  add_test(NAME fixtures_campaign_${_name}_loads
           COMMAND $<TARGET_FILE:rig_campaign_test> --gtest_filter=ShippedPlan.Loads)
  set_tests_properties(fixtures_campaign_${_name}_loads PROPERTIES LABELS unit
                       ENVIRONMENT "RIG_PLAN=${plan}")
endforeach()

# The smoke campaign end to end: -j 2 writes a summary and a junit.xml that a
# real XML parser accepts, and its two shards merged give the same summary.
add_test(NAME trial.campaign_smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_smoke.sh $<TARGET_FILE:lgmd-rig>
                 ${PROJECT_SOURCE_DIR}/fixtures/campaigns/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(trial.campaign_smoke PROPERTIES LABELS trial TIMEOUT 900)
