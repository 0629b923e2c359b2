# Host-only: Params from YAML (used by lgmd-replay --params, the open-loop
# trial tool and the rig), and the bounded, strict YAML reading every
# loader of a file given on a command line or in a scenario goes through.
find_package(yaml-cpp REQUIRED)
add_library(yaml_input STATIC src/yaml_input.cpp)
target_include_directories(yaml_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(yaml_input PUBLIC yaml-cpp)
rig_warnings(yaml_input)

add_library(lgmd_params_yaml STATIC src/params_yaml.cpp)
target_include_directories(lgmd_params_yaml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lgmd_params_yaml PUBLIC lgmd PRIVATE yaml_input yaml-cpp)
rig_warnings(lgmd_params_yaml)

if(RIG_FUZZ)
  foreach(lib yaml_input lgmd_params_yaml lgmd)
    rig_fuzz_instrument(${lib})
  endforeach()
  rig_fuzzer(fuzz_lgmd_params fuzz/fuzz_lgmd_params.cpp lgmd_params_yaml)
endif()
