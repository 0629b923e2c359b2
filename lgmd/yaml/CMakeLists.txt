# Host-only: Params from YAML (used by lgmd-replay --params, the open-loop
# trial tool and the rig).
find_package(yaml-cpp REQUIRED)
add_library(lgmd_params_yaml STATIC src/params_yaml.cpp)
target_include_directories(lgmd_params_yaml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lgmd_params_yaml PUBLIC lgmd PRIVATE yaml-cpp)
rig_warnings(lgmd_params_yaml)
