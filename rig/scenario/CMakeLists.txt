# rig/scenario: the trial description format (YAML) and its schema checks.
find_package(yaml-cpp REQUIRED)
add_library(rig_scenario STATIC src/yaml_fields.cpp src/load.cpp src/sensor_faults.cpp)
target_include_directories(rig_scenario PUBLIC include)
target_link_libraries(rig_scenario PUBLIC protocols PRIVATE yaml-cpp)
rig_warnings(rig_scenario)
