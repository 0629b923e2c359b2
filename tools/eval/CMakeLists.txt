# tools/eval: the C-LGMD evaluation on generated training and validation
# sets (lgmd-eval; scripts/lgmd-eval.sh).
add_library(lgmd_eval STATIC src/eval_sets.cpp src/evaluate.cpp)
target_include_directories(lgmd_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lgmd_eval PUBLIC lgmd stimgen)
rig_warnings(lgmd_eval)

add_executable(lgmd-eval src/eval_main.cpp)
target_link_libraries(lgmd-eval PRIVATE lgmd_eval lgmd_params_yaml replay_video)
rig_warnings(lgmd-eval)
