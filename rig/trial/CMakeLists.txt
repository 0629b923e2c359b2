# rig/trial: one whole-system trial: the loop, outcome, verdict, outputs.
add_library(rig_trial STATIC src/verdict.cpp src/timeline.cpp src/plots.cpp src/world_from_scenario.cpp)
target_include_directories(rig_trial PUBLIC include)
target_link_libraries(rig_trial PUBLIC rig_scenario PUBLIC rig_world PRIVATE rig_plot ${OpenCV_LIBS})
rig_warnings(rig_trial)
