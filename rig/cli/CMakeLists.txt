# lgmd-rig, the rig's command line.
add_executable(lgmd-rig main.cpp)
target_link_libraries(lgmd-rig PRIVATE rig_scenario rig_trial rig_campaign rig_bringup)
target_compile_definitions(lgmd-rig PRIVATE
  RIG_DEFAULT_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures"
  RIG_DEFAULT_SCENARIO="arena-static-left")
rig_warnings(lgmd-rig)
