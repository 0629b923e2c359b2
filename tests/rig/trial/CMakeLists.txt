add_executable(rig_trial_test verdict_test.cpp plots_test.cpp)
target_link_libraries(rig_trial_test PRIVATE rig_trial_report ${OpenCV_LIBS} GTest::gtest_main)
rig_warnings(rig_trial_test)
gtest_discover_tests(rig_trial_test PROPERTIES LABELS unit)

add_executable(rig_trial_faults_test link_faults_test.cpp sensor_fault_injector_test.cpp camera_fault_injector_test.cpp
  process_fault_injector_test.cpp bus_fault_injector_test.cpp param_upload_test.cpp fault_tally_test.cpp)
target_link_libraries(rig_trial_faults_test PRIVATE rig_trial GTest::gtest_main)
target_compile_definitions(rig_trial_faults_test PRIVATE RIG_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures")
rig_warnings(rig_trial_faults_test)
gtest_discover_tests(rig_trial_faults_test PROPERTIES LABELS unit)

add_executable(rig_trial_outputs_test trial_outputs_test.cpp)
target_link_libraries(rig_trial_outputs_test PRIVATE rig_trial ${OpenCV_LIBS} GTest::gtest_main)
rig_warnings(rig_trial_outputs_test)
gtest_discover_tests(rig_trial_outputs_test PROPERTIES LABELS unit)

add_executable(rig_trial_observers_test observers_test.cpp)
target_link_libraries(rig_trial_observers_test PRIVATE rig_trial GTest::gtest_main)
rig_warnings(rig_trial_observers_test)
gtest_discover_tests(rig_trial_observers_test PROPERTIES LABELS unit)

add_executable(rig_motor_harness_test motor_harness_test.cpp)
target_link_libraries(rig_motor_harness_test PRIVATE rig_trial GTest::gtest_main)
target_compile_definitions(rig_motor_harness_test PRIVATE
  RIG_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/fixtures")
rig_warnings(rig_motor_harness_test)
gtest_discover_tests(rig_motor_harness_test PROPERTIES LABELS unit)

# Whole-system trials (label "trial"): both firmware processes, the Bullet
# world and every emulator, through lgmd-rig.
add_test(NAME trial.determinism
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:lgmd-rig>
                 hover-push-left ${CMAKE_CURRENT_BINARY_DIR}/determinism)
set_tests_properties(trial.determinism PROPERTIES LABELS trial TIMEOUT 600)

# The SocketCAN path: a whole trial with the FC's sensor bus on vcan0, seen
# by candump (label socketcan: .ci/steps/30-socketcan.sh runs it inside UML).
add_test(NAME trial.socketcan_vcan0
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/socketcan)
set_tests_properties(trial.socketcan_vcan0 PROPERTIES LABELS "socketcan;trial" TIMEOUT 900)

# A sensor-bus fault on the SocketCAN path (label socketcan, inside UML).
add_test(NAME trial.socketcan_bus_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_bus_faults_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/socketcan_bus_faults)
set_tests_properties(trial.socketcan_bus_faults PROPERTIES LABELS "socketcan;trial" TIMEOUT 900)

# The control run: the arena flight with the FC ignoring escapes must collide
# (lgmd-rig exits 0 only when the required collision happened), so the arena
# trials are able to fail.
add_test(NAME trial.control_collides
         COMMAND lgmd-rig run control-no-avoidance --out ${CMAKE_CURRENT_BINARY_DIR}/control
                 --save-camera-every 0)
set_tests_properties(trial.control_collides PROPERTIES LABELS trial TIMEOUT 600)

# The main job on its own (seed 1), also run under the sanitizers
# (.ci/steps/60-sanitizers.sh names it).
add_test(NAME trial.arena-static-left
         COMMAND lgmd-rig run arena-static-left --seed 1 --out ${CMAKE_CURRENT_BINARY_DIR}/arena-static-left
                 --save-camera-every 0)
set_tests_properties(trial.arena-static-left PROPERTIES LABELS trial TIMEOUT 600)

# The paper's arena flights (seeds 1-2 of each; scripts/margin-table.py on a
# `lgmd-rig sweep --seeds 10` gives the full table, docs/scenarios.md): the
# vehicle must not collide, every escape the FC acts on must go to the free
# side (pass.escape_allowed in each scenario), and every trial must keep at
# least 0.15 m to the obstacle.
add_test(NAME trial.arena_margin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/margin_sweep.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/arena_margin 0.15 2
                 arena-static-left arena-static-right arena-static-above arena-static-below
                 arena-intruder-headon arena-intruder-side)
# Label seed_sweep: the same trials over many seeds, left out under the
# sanitizers (.ci/steps/60-sanitizers.sh), where single trials run the code.
set_tests_properties(trial.arena_margin PROPERTIES LABELS "trial;seed_sweep" TIMEOUT 900)

# The paper's hovering test: an object pushed toward the hovering vehicle from
# each of four directions, 10 seeds each. Every trial must pass (escapes away
# from the object, no collision) with at least 0.15 m of clearance: measured
# worst 0.152 m (hover-push-up seed 3, a drop confirmed 0.25 s before the
# closest approach; docs/scenarios.md, "Margins").
add_test(NAME trial.hovering_sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/margin_sweep.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/hovering_sweep 0.15 10
                 hover-push-left hover-push-right hover-push-up hover-push-down)
set_tests_properties(trial.hovering_sweep PROPERTIES LABELS "trial;seed_sweep" TIMEOUT 1200)

# The escape survives a bad detector link, and the FC counts what it dropped.
add_test(NAME trial.link_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/link_faults_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/link_faults)
set_tests_properties(trial.link_faults PROPERTIES LABELS trial TIMEOUT 600)

# Every shipped scenario's verdict.json is strict JSON (no inf/nan, UTF-8).
add_test(NAME trial.json_strict
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/json_strict.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_SOURCE_DIR}/fixtures ${CMAKE_CURRENT_BINARY_DIR}/json_strict)
set_tests_properties(trial.json_strict PROPERTIES LABELS trial TIMEOUT 900)

# SIGKILL of the rig mid-trial leaves no shared memory and no firmware process.
add_test(NAME trial.sigkill_leaves_nothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigkill_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/sigkill)
set_tests_properties(trial.sigkill_leaves_nothing PROPERTIES LABELS trial TIMEOUT 300)

# SIGINT/SIGTERM mid-trial: a verdict that says so, every log flushed, nothing
# of an earlier trial left beside it, no shared memory, no firmware process.
add_test(NAME trial.interrupted_says_so
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
set_tests_properties(trial.interrupted_says_so PROPERTIES LABELS trial TIMEOUT 300)
# The radio link's faults reach the radio and are counted (or reported when
# they never struck); radio fields an nRF24 has no use for are refused.
add_test(NAME trial.radio_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/radio_faults_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/radio_faults)
set_tests_properties(trial.radio_faults PROPERTIES LABELS trial TIMEOUT 600)

# The verdict's escapes from the FC's escape_decision telemetry; unknown
# when the radio delivers none of it.
add_test(NAME trial.escape_report
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/escape_report_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${PROJECT_SOURCE_DIR}/fixtures/scenarios ${CMAKE_CURRENT_BINARY_DIR}/escape_report)
set_tests_properties(trial.escape_report PROPERTIES LABELS trial TIMEOUT 900)

# Every sensor fault at its physical face, applied and counted in a whole trial.
add_test(NAME trial.sensor_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sensor_faults_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/sensor_faults)
set_tests_properties(trial.sensor_faults PROPERTIES LABELS trial TIMEOUT 600)

# Sensor-bus faults (sensor_bus.faults) in whole trials: counted, seen by the FC, judged.
add_test(NAME trial.bus_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bus_faults_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/bus_faults)
set_tests_properties(trial.bus_faults PROPERTIES LABELS trial TIMEOUT 600)

# Camera image faults in whole trials: counted, and a blinded camera escapes nothing.
add_test(NAME trial.camera_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/camera_faults_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/camera_faults)
set_tests_properties(trial.camera_faults PROPERTIES LABELS trial TIMEOUT 600)

# Process faults (processes.*): the detector crashing, hanging (named by the
# hang detector) and rebooting, the FC rebooting; the FC's reaction judged by
# pass.failsafe_within_s and pass.mode_after_fault; logs the same across a reboot.
add_test(NAME trial.process_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/process_faults_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/process_faults)
set_tests_properties(trial.process_faults PROPERTIES LABELS trial TIMEOUT 600)

# lgmd.params: the set sent over the link, acknowledged and named in the
# verdict; lost acks fail the trial; out-of-range values refused on loading.
add_test(NAME trial.lgmd_params
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lgmd_params_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_SOURCE_DIR}/fixtures ${CMAKE_CURRENT_BINARY_DIR}/lgmd_params)
set_tests_properties(trial.lgmd_params PROPERTIES LABELS trial TIMEOUT 600)

# lgmd-rig run --mavlink-udp: the telemetry live on UDP as MAVLink v2,
# decoded here, the same bytes for the same seed, and counted, never fatal,
# with nobody listening.
add_test(NAME trial.mavlink_udp
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_udp_trial.py $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/mavlink_udp)
set_tests_properties(trial.mavlink_udp PROPERTIES LABELS trial TIMEOUT 600)

# lgmd-rig run --tap detector_fc=PATH: a live read-only copy of the link's
# delivered bytes; a reader that stops never stalls the trial.
add_test(NAME trial.tap
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tap_trial.py $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/tap)
set_tests_properties(trial.tap PROPERTIES LABELS trial TIMEOUT 600)

# lgmd-rig run --realtime: a hover on the wall clock passes and reports its
# lateness; a world slowed past the bound fails as fallen behind; SIGINT
# still ends it with a verdict; the options that need it are refused without.
add_test(NAME trial.realtime
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/realtime_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${CMAKE_CURRENT_BINARY_DIR}/realtime)
set_tests_properties(trial.realtime PROPERTIES LABELS trial TIMEOUT 300)

# --realtime --board detector=DEV against a stand-in board (a free-running
# host detector behind scripts/board-standin.py): both directions of the
# link cross the tty, a hang-up is named, misuse is refused.
add_test(NAME trial.board_standin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_standin_trial.sh $<TARGET_FILE:lgmd-rig>
                 $<TARGET_FILE:lgmd-detector> ${PROJECT_SOURCE_DIR}/scripts/board-standin.py
                 ${CMAKE_CURRENT_BINARY_DIR}/board_standin)
set_tests_properties(trial.board_standin PROPERTIES LABELS trial TIMEOUT 300)

# --realtime --board fc=DEV,console=DEV2,can=vcan0 against a stand-in HIL
# board (the host FC free-running on vcan0 behind scripts/board-standin.sh
# fc): flown from its motor reports, its sensors served on the interface; a
# hang-up is named (label socketcan: inside UML).
add_test(NAME trial.fc_board_standin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fc_board_standin_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${PROJECT_SOURCE_DIR}/scripts/board-standin.sh $<TARGET_FILE_DIR:fc-firmware>
                 ${CMAKE_CURRENT_BINARY_DIR}/fc_board_standin)
set_tests_properties(trial.fc_board_standin PROPERTIES LABELS "socketcan;trial" TIMEOUT 600)

# The same against fc-firmware-hil.elf itself, free-running in the STM32F407
# emulator (board-standin.sh fc --image, tools/board_standin): the frames
# and bytes a real HIL board sends. Label socketcan only (vcan0: UML); it
# reads the image from RIG_BOARD_IMAGES_DIR (scripts/board-size.sh, which
# CI runs before the SocketCAN step) and fails when it is not there.
add_test(NAME trial.fc_board_standin_image
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fc_board_standin_trial.sh $<TARGET_FILE:lgmd-rig>
                 ${PROJECT_SOURCE_DIR}/scripts/board-standin.sh $<TARGET_FILE_DIR:stm32f4-standin>
                 ${CMAKE_CURRENT_BINARY_DIR}/fc_board_standin_image ${RIG_BOARD_IMAGES_DIR}/fc-firmware-hil.elf)
set_tests_properties(trial.fc_board_standin_image PROPERTIES LABELS "socketcan;trial" TIMEOUT 600)
