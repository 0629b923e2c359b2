# Tests of lgmd/ (the model library and its YAML loader).
add_executable(lgmd_tests test_layers.cpp test_subfield.cpp test_model.cpp test_escape.cpp
                          test_params.cpp test_directional.cpp test_distractors.cpp
                          test_portable_math.cpp)
target_link_libraries(lgmd_tests PRIVATE lgmd stimgen GTest::gtest_main)
target_include_directories(lgmd_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_include_directories(lgmd_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
rig_warnings(lgmd_tests)
gtest_discover_tests(lgmd_tests PROPERTIES LABELS unit)

add_executable(lgmd_yaml_tests yaml/test_params_yaml.cpp)
target_link_libraries(lgmd_yaml_tests PRIVATE lgmd_params_yaml GTest::gtest_main)
rig_warnings(lgmd_yaml_tests)
gtest_discover_tests(lgmd_yaml_tests PROPERTIES LABELS unit)

# The public stimuli (outside the repository): label "stimuli".
add_executable(lgmd_stimuli_tests stimuli/test_public_stimuli.cpp)
target_link_libraries(lgmd_stimuli_tests PRIVATE lgmd replay_video GTest::gtest_main)
target_compile_definitions(lgmd_stimuli_tests PRIVATE LGMD_STIMULI_DIR="${LGMD_STIMULI_DIR}")
rig_warnings(lgmd_stimuli_tests)
gtest_discover_tests(lgmd_stimuli_tests PROPERTIES LABELS stimuli)
