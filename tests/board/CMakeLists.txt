# tests/board: the STM32F4 port.
#   board build (arm-none-eabi): board-smoke.elf, the QEMU smoke firmware, and
#     board-fault.elf, which must end in the fault handler (both run by
#     tests/board/run-qemu-smoke.sh from .ci/steps/50-board.sh)
#   host build: board_unit_tests (label unit): the port's register arithmetic,
#     frame-buffer rules, pin-out and interrupt/thread ring, which need no hardware
if(RIG_BOARD_BUILD)
  add_executable(board-smoke ${CMAKE_CURRENT_SOURCE_DIR}/smoke/smoke_main.cpp)
  target_link_libraries(board-smoke PRIVATE hal_stm32f4)
  rig_firmware_flags(board-smoke)
  # Nothing in CCM: QEMU 7.2's netduinoplus2 maps no memory at 0x10000000.
  # Frame buffers for two 32x24 YUV422 frames (the camera checks).
  rig_board_image(board-smoke SEMIHOSTING FRAME_BUFFER_BYTES 3072)

  add_executable(board-fault ${CMAKE_CURRENT_SOURCE_DIR}/fault/fault_main.cpp)
  target_link_libraries(board-fault PRIVATE hal_stm32f4)
  rig_firmware_flags(board-fault)
  rig_board_image(board-fault SEMIHOSTING)
  return()
endif()

add_executable(board_unit_tests
  ${CMAKE_CURRENT_SOURCE_DIR}/timing_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/spsc_ring_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/board_config_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frame_slots_test.cpp)
# Only the hardware-free headers of the port are used on the host.
target_include_directories(board_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/hal/stm32f4/include)
target_link_libraries(board_unit_tests PRIVATE hal GTest::gtest_main)
rig_warnings(board_unit_tests)
gtest_discover_tests(board_unit_tests PROPERTIES LABELS unit)
