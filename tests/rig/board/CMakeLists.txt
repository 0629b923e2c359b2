# rig/board: the I2C adapter against the rig's device emulators (label unit),
# and board images in a BoardEndpoint (label board: they need the
# arm-none-eabi build from scripts/board-size.sh; RIG_BOARD_IMAGES_DIR as in
# tests/emulators/stm32f4).
add_executable(rig_board_tests i2c_target_devices_test.cpp board_endpoint_test.cpp image_digest_test.cpp
               quantum_worker_test.cpp spi_devices_test.cpp)
target_link_libraries(rig_board_tests PRIVATE rig_board emulator_mpu6050 emulator_px4flow emulator_ranger
                      emulators_camera emulator_nrf24l01 GTest::gtest_main)
# The hand-assembled Thumb programs of the emulator's own tests.
target_include_directories(rig_board_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/emulators/stm32f4)
rig_warnings(rig_board_tests)
gtest_discover_tests(rig_board_tests PROPERTIES LABELS unit)

add_executable(rig_board_image_tests board_images_test.cpp board_detector_camera_test.cpp)
target_link_libraries(rig_board_image_tests PRIVATE rig_board rig_sensor_bus emulator_mpu6050 emulator_px4flow
                      emulator_ranger emulators_camera emulator_nrf24l01 protocols GTest::gtest_main)
target_compile_definitions(rig_board_image_tests PRIVATE RIG_BOARD_IMAGES_DIR_DEFAULT="${RIG_BOARD_IMAGES_DIR}")
rig_warnings(rig_board_image_tests)
gtest_discover_tests(rig_board_image_tests PROPERTIES LABELS board)

# Process faults on the FC board image in short trials (label board: the
# image; trial: lgmd-rig with the host detector).
add_test(NAME trial.board_process_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_process_faults_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${RIG_BOARD_IMAGES_DIR} ${CMAKE_CURRENT_BINARY_DIR}/board_process_faults)
set_tests_properties(trial.board_process_faults PROPERTIES LABELS "board;trial" TIMEOUT 900)

# The detector's board image in short trials: its DCMI fed the rendered
# camera, its results to the host FC, two runs compared; then both images.
add_test(NAME trial.board_detector
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_detector_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${RIG_BOARD_IMAGES_DIR} ${CMAKE_CURRENT_BINARY_DIR}/board_detector)
set_tests_properties(trial.board_detector PROPERTIES LABELS "board;trial" TIMEOUT 900)

# The board FC's radio telemetry in whole trials (label board, trial; and
# whole_flight: .ci/steps/60-sanitizers.sh leaves the whole-flight board
# trials to the uninstrumented board step).
add_test(NAME trial.board_radio
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_radio_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${RIG_BOARD_IMAGES_DIR} ${CMAKE_CURRENT_BINARY_DIR}/board_radio)
set_tests_properties(trial.board_radio PROPERTIES LABELS "board;trial;whole_flight" TIMEOUT 900)

# The HIL FC image flying hover-push-left with bxCAN1's far side on the
# trial's sensor-bus server, twice (label board: the image; trial: lgmd-rig;
# whole_flight as trial.board_radio).
add_test(NAME trial.board_hil_hover
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_hil_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${RIG_BOARD_IMAGES_DIR} ${CMAKE_CURRENT_BINARY_DIR}/board_hil_hover)
set_tests_properties(trial.board_hil_hover PROPERTIES LABELS "board;trial;whole_flight" TIMEOUT 1800)

# lgmd-rig sweep --firmware fc=board: every trial runs the given image
# (label board: the image; trial: lgmd-rig).
add_test(NAME trial.board_sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_sweep_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${RIG_BOARD_IMAGES_DIR} ${CMAKE_CURRENT_BINARY_DIR}/board_sweep)
set_tests_properties(trial.board_sweep PROPERTIES LABELS "board;trial" TIMEOUT 600)

# The paper's experiments flown by both board images (hovering test seeds
# 1-2, the six arena flights seed 1): every trial passes. whole_flight: run
# in the board step only, not under the sanitizers.
add_test(NAME trial.board_paper_experiments
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_paper_trials.sh $<TARGET_FILE:lgmd-rig>
                 ${RIG_BOARD_IMAGES_DIR} ${CMAKE_CURRENT_BINARY_DIR}/board_paper_experiments
                 ${PROJECT_SOURCE_DIR}/scripts/margin-table.py)
set_tests_properties(trial.board_paper_experiments PROPERTIES LABELS "board;trial;whole_flight" TIMEOUT 1200 PROCESSORS 2)
