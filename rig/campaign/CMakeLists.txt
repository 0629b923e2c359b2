# rig/campaign: fault campaigns: a plan of scenarios x seeds x a fault matrix,
# run as parallel `lgmd-rig run` processes, with progress, shards and reports.
find_package(yaml-cpp REQUIRED)
add_library(rig_campaign STATIC
  src/plan.cpp
  src/derived_scenario.cpp
  src/summary.cpp
  src/junit.cpp
  src/levels_plot.cpp
  src/runner.cpp
  src/campaign_cli.cpp)
target_include_directories(rig_campaign PUBLIC include)
target_link_libraries(rig_campaign PUBLIC rig_scenario yaml-cpp PRIVATE rig_plot ${OpenCV_LIBS})
rig_warnings(rig_campaign)
