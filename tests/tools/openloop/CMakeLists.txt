# lgmd-openloop: options (unit) and whole trials through the real detector
# firmware process (trial; the shared stimuli also carry the label stimuli).

add_executable(openloop_options_test openloop_options_test.cpp)
target_link_libraries(openloop_options_test PRIVATE openloop_app GTest::gtest_main)
rig_warnings(openloop_options_test)
gtest_discover_tests(openloop_options_test PROPERTIES LABELS unit)

add_library(openloop_trial_support STATIC trial_support.cpp)
target_include_directories(openloop_trial_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(openloop_trial_support PUBLIC openloop_app replay_app lgmd detector_core GTest::gtest)
target_compile_definitions(openloop_trial_support PUBLIC
  LGMD_DETECTOR_EXE="$<TARGET_FILE:lgmd-detector>"
  RIG_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures")
rig_warnings(openloop_trial_support)

add_executable(openloop_trial_test openloop_trial_test.cpp)
target_link_libraries(openloop_trial_test PRIVATE openloop_trial_support GTest::gtest_main)
add_dependencies(openloop_trial_test lgmd-detector)
rig_warnings(openloop_trial_test)
gtest_discover_tests(openloop_trial_test PROPERTIES LABELS trial DISCOVERY_TIMEOUT 30)

# Directional stimuli made by lgmd-stimgen's library (tools/stimgen).
add_executable(openloop_directional_test openloop_directional_test.cpp)
target_link_libraries(openloop_directional_test PRIVATE openloop_trial_support stimgen GTest::gtest_main)
add_dependencies(openloop_directional_test lgmd-detector)
rig_warnings(openloop_directional_test)
gtest_discover_tests(openloop_directional_test PROPERTIES LABELS trial DISCOVERY_TIMEOUT 30)

add_executable(openloop_stimuli_test openloop_stimuli_test.cpp)
target_link_libraries(openloop_stimuli_test PRIVATE openloop_trial_support GTest::gtest_main)
add_dependencies(openloop_stimuli_test lgmd-detector)
target_compile_definitions(openloop_stimuli_test PRIVATE LGMD_STIMULI_DIR="${LGMD_STIMULI_DIR}"
                                                   RIG_BOARD_IMAGES_DIR_DEFAULT="${RIG_BOARD_IMAGES_DIR}")
rig_warnings(openloop_stimuli_test)
# One CTest test for the six (gtest_discover_tests cannot carry two labels),
# and one for the six through the detector's board image (board-size.sh
# builds it; the board step runs it).
add_test(NAME openloop_shared_stimuli COMMAND openloop_stimuli_test --gtest_filter=-*BoardImage*)
set_tests_properties(openloop_shared_stimuli PROPERTIES LABELS "trial;stimuli" TIMEOUT 600)
add_test(NAME openloop_board_stimuli COMMAND openloop_stimuli_test --gtest_filter=*BoardImage*)
set_tests_properties(openloop_board_stimuli PROPERTIES LABELS "trial;stimuli;board" TIMEOUT 900)
