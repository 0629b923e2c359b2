# Test firmwares (each a real firmware_main linked with the host port) and
# the tests that run them as processes under rig::process.
foreach(fw echo hang crash exit camera forking)
  add_executable(${fw}_firmware ${fw}_firmware.cpp)
  target_link_libraries(${fw}_firmware PRIVATE hal_host)
  rig_warnings(${fw}_firmware)
endforeach()

add_executable(rig_process_guard_helper guard_helper.cpp)
target_link_libraries(rig_process_guard_helper PRIVATE rig_process)
rig_warnings(rig_process_guard_helper)

add_executable(rig_process_test firmware_process_test.cpp free_running_test.cpp port_fault_test.cpp
  fd_hygiene_test.cpp)
target_link_libraries(rig_process_test PRIVATE rig_process hal emulators_bus protocols GTest::gtest_main)
target_compile_definitions(rig_process_test PRIVATE
  ECHO_FIRMWARE="$<TARGET_FILE:echo_firmware>"
  HANG_FIRMWARE="$<TARGET_FILE:hang_firmware>"
  CRASH_FIRMWARE="$<TARGET_FILE:crash_firmware>"
  EXIT_FIRMWARE="$<TARGET_FILE:exit_firmware>"
  CAMERA_FIRMWARE="$<TARGET_FILE:camera_firmware>"
  FORKING_FIRMWARE="$<TARGET_FILE:forking_firmware>")
add_dependencies(rig_process_test echo_firmware hang_firmware crash_firmware exit_firmware
                 camera_firmware forking_firmware)
rig_warnings(rig_process_test)
gtest_discover_tests(rig_process_test PROPERTIES LABELS trial TIMEOUT 60)

# Kills a stand-in rig and checks that its firmware and PTY are gone; serial,
# because a PTY opened by a test running beside it could take the same
# /dev/pts number.
add_executable(rig_process_guard_test child_guard_test.cpp)
target_link_libraries(rig_process_guard_test PRIVATE GTest::gtest_main)
target_compile_definitions(rig_process_guard_test PRIVATE
  ECHO_FIRMWARE="$<TARGET_FILE:echo_firmware>"
  FORKING_FIRMWARE="$<TARGET_FILE:forking_firmware>"
  GUARD_HELPER="$<TARGET_FILE:rig_process_guard_helper>")
add_dependencies(rig_process_guard_test echo_firmware forking_firmware rig_process_guard_helper)
rig_warnings(rig_process_guard_test)
gtest_discover_tests(rig_process_guard_test PROPERTIES LABELS trial TIMEOUT 60 RUN_SERIAL TRUE)

# The same process with its sensor bus on vcan0 (label socketcan).
add_executable(rig_process_socketcan_test socketcan_process_test.cpp)
target_link_libraries(rig_process_socketcan_test PRIVATE rig_process hal emulators_bus protocols GTest::gtest_main)
target_compile_definitions(rig_process_socketcan_test PRIVATE ECHO_FIRMWARE="$<TARGET_FILE:echo_firmware>")
add_dependencies(rig_process_socketcan_test echo_firmware)
rig_warnings(rig_process_socketcan_test)
gtest_discover_tests(rig_process_socketcan_test PROPERTIES LABELS socketcan TIMEOUT 120)

# What a quantum costs (prints figures; not a test).
if(RIG_BUILD_BENCHMARKS)
  add_executable(rig_process_bench lockstep_bench.cpp)
  target_link_libraries(rig_process_bench PRIVATE rig_process emulators_bus protocols benchmark::benchmark)
  target_compile_definitions(rig_process_bench PRIVATE ECHO_FIRMWARE="$<TARGET_FILE:echo_firmware>")
  add_dependencies(rig_process_bench echo_firmware)
  rig_warnings(rig_process_bench)
endif()
