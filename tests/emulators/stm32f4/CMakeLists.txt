# Tests of the STM32F407 emulator: each model against the RM0090 behaviour
# it claims (label unit), hand-assembled programs on the whole machine
# (label unit), and the board images built by scripts/board-size.sh (label
# board: they need the arm-none-eabi build; .ci/steps/50-board.sh runs them
# after it). The image folder is RIG_BOARD_IMAGES_DIR (a CMake cache
# variable, overridden by the environment variable of the same name).
add_executable(emulator_stm32f4_tests
  advanced_timer_test.cpp
  bxcan_test.cpp
  dcmi_dma_test.cpp
  dwt_test.cpp
  elf_image_test.cpp
  gpio_test.cpp
  i2c_test.cpp
  machine_test.cpp
  nvic_test.cpp
  poll_skipper_test.cpp
  profile_test.cpp
  rcc_test.cpp
  semihosting_test.cpp
  spi_test.cpp
  spi_chip_selects_test.cpp
  system_control_test.cpp
  systick_test.cpp
  usart_test.cpp)
target_link_libraries(emulator_stm32f4_tests PRIVATE emulator_stm32f4 GTest::gtest_main)
rig_warnings(emulator_stm32f4_tests)
gtest_discover_tests(emulator_stm32f4_tests PROPERTIES LABELS unit)

add_executable(emulator_stm32f4_image_tests board_images_test.cpp)
target_link_libraries(emulator_stm32f4_image_tests PRIVATE emulator_stm32f4 GTest::gtest_main)
target_compile_definitions(emulator_stm32f4_image_tests PRIVATE
  RIG_BOARD_IMAGES_DIR_DEFAULT="${RIG_BOARD_IMAGES_DIR}")
rig_warnings(emulator_stm32f4_image_tests)
gtest_discover_tests(emulator_stm32f4_image_tests PROPERTIES LABELS board)
