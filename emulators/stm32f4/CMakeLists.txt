# STM32F407 board emulator: a Unicorn Cortex-M4 core with the chip's memory
# map and register-level peripheral models (docs/stm32f4_emulator.md), and
# stm32f4-run, which runs a board image and prints its USART output.
find_library(UNICORN_LIBRARY unicorn REQUIRED)
find_path(UNICORN_INCLUDE_DIR unicorn/unicorn.h REQUIRED)

add_library(emulator_stm32f4 STATIC
  src/address_map.cpp
  src/dcmi.cpp
  src/dma.cpp
  src/bxcan.cpp
  src/advanced_timer.cpp
  src/dwt.cpp
  src/elf_image.cpp
  src/gpio.cpp
  src/i2c.cpp
  src/machine.cpp
  src/machine_exceptions.cpp
  src/machine_run.cpp
  src/nvic.cpp
  src/peripheral.cpp
  src/poll_skipper.cpp
  src/profile.cpp
  src/rcc.cpp
  src/semihosting.cpp
  src/spi.cpp
  src/spi_chip_selects.cpp
  src/system_control.cpp
  src/systick.cpp
  src/usart.cpp)
target_include_directories(emulator_stm32f4 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(emulator_stm32f4 PRIVATE ${UNICORN_INCLUDE_DIR})
target_link_libraries(emulator_stm32f4 PRIVATE ${UNICORN_LIBRARY})
rig_warnings(emulator_stm32f4)

add_executable(stm32f4-run tools/stm32f4_run.cpp)
target_link_libraries(stm32f4-run PRIVATE emulator_stm32f4)
rig_warnings(stm32f4-run)
