# The host port: command line (unit) and SocketCAN on vcan0 (socketcan: run
# directly on a kernel with vcan, else through scripts/in-uml.sh; see
# .ci/steps/30-socketcan.sh).
add_executable(hal_host_command_line_test command_line_test.cpp)
target_link_libraries(hal_host_command_line_test PRIVATE hal_host_port GTest::gtest_main)
rig_warnings(hal_host_command_line_test)
gtest_discover_tests(hal_host_command_line_test PROPERTIES LABELS unit)

add_executable(hal_host_socketcan_test socketcan_test.cpp)
target_link_libraries(hal_host_socketcan_test PRIVATE hal_host_port protocols GTest::gtest_main)
target_compile_definitions(hal_host_socketcan_test PRIVATE
  CANDUMP_EXECUTABLE="candump" CANSEND_EXECUTABLE="cansend")
rig_warnings(hal_host_socketcan_test)
gtest_discover_tests(hal_host_socketcan_test PROPERTIES LABELS socketcan TIMEOUT 120)

add_executable(hal_host_fd_can_link_test fd_can_link_test.cpp)
target_link_libraries(hal_host_fd_can_link_test PRIVATE hal_host_port protocols GTest::gtest_main)
rig_warnings(hal_host_fd_can_link_test)
gtest_discover_tests(hal_host_fd_can_link_test PROPERTIES LABELS unit)

add_executable(hal_host_channel_test channel_test.cpp)
target_link_libraries(hal_host_channel_test PRIVATE hal_host_port Threads::Threads GTest::gtest_main)
rig_warnings(hal_host_channel_test)
gtest_discover_tests(hal_host_channel_test PROPERTIES LABELS unit)

# The firmware's side of lockstep (host_clock.cpp, private to the port),
# against a test standing in for the rig.
add_executable(hal_host_clock_test host_clock_test.cpp)
target_link_libraries(hal_host_clock_test PRIVATE hal_host_port protocols GTest::gtest_main)
target_include_directories(hal_host_clock_test PRIVATE ${PROJECT_SOURCE_DIR}/hal/host/src)
rig_warnings(hal_host_clock_test)
gtest_discover_tests(hal_host_clock_test PROPERTIES LABELS unit TIMEOUT 30)

add_executable(hal_host_spin_policy_test spin_policy_test.cpp)
target_link_libraries(hal_host_spin_policy_test PRIVATE hal_host_port GTest::gtest_main)
rig_warnings(hal_host_spin_policy_test)
gtest_discover_tests(hal_host_spin_policy_test PROPERTIES LABELS unit)

# The port's USART on a PTY (pty_uart.cpp, private to the port): line-status
# flags from the Grant's rx runs, and the RX ring.
add_executable(hal_host_pty_uart_test pty_uart_test.cpp)
target_link_libraries(hal_host_pty_uart_test PRIVATE hal_host_port protocols GTest::gtest_main)
target_include_directories(hal_host_pty_uart_test PRIVATE ${PROJECT_SOURCE_DIR}/hal/host/src)
rig_warnings(hal_host_pty_uart_test)
gtest_discover_tests(hal_host_pty_uart_test PROPERTIES LABELS unit)
