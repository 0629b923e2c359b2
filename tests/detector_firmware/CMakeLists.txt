# Tests of detector_firmware (the detector firmware) on an in-process board; the
# trials through the real firmware process are in tests/tools/openloop.
add_library(detector_bench STATIC detector_bench.cpp)
target_include_directories(detector_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(detector_bench PUBLIC hal protocols emulators_camera)
rig_warnings(detector_bench)

add_executable(detector_test
  ov7670_setup_test.cpp
  luma_downsample_test.cpp
  detector_test.cpp
  param_message_test.cpp)
target_link_libraries(detector_test PRIVATE detector_core detector_bench GTest::gtest_main)
rig_warnings(detector_test)
gtest_discover_tests(detector_test PROPERTIES LABELS unit)

add_executable(detector_firmware_main_test firmware_main_test.cpp
               $<TARGET_OBJECTS:detector_firmware_main>)
target_link_libraries(detector_firmware_main_test PRIVATE detector_core detector_bench GTest::gtest_main)
rig_warnings(detector_firmware_main_test)
gtest_discover_tests(detector_firmware_main_test PROPERTIES LABELS unit)

# The flight parameters: compiled-in table == fixtures/lgmd/detector-flight.yaml.
add_executable(detector_flight_params_test flight_params_test.cpp)
target_link_libraries(detector_flight_params_test PRIVATE detector_core lgmd_params_yaml GTest::gtest_main)
target_compile_definitions(detector_flight_params_test PRIVATE
  RIG_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures")
rig_warnings(detector_flight_params_test)
gtest_discover_tests(detector_flight_params_test PROPERTIES LABELS unit)
