# detector_firmware: the detector board's firmware (portable: board and host).
#   detector_core        set-up, down-sampling, link, main loop (no heap, no OS)
#   lgmd-detector        host process (links hal_host, run by rig/process)
#   lgmd-detector.elf    board image (links hal_stm32f4 via rig_board_image)
#   lgmd-detector-budget host tool: prints the RAM budget of the board build
#   detector_flight_params  the compiled-in C-LGMD set alone (header only), for
#                        the rig's scenario loader (lgmd.params starts from it);
#                        the only target of a fuzzing build
add_library(detector_flight_params INTERFACE)
target_include_directories(detector_flight_params INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(detector_flight_params INTERFACE lgmd)
if(RIG_FUZZ)
  return()
endif()

add_library(detector_core STATIC
  src/ov7670_setup.cpp
  src/luma_downsample.cpp
  src/tx_queue.cpp
  src/param_message.cpp
  src/detector.cpp)
target_include_directories(detector_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(detector_core PUBLIC lgmd hal protocols)
rig_firmware_flags(detector_core)

# firmware_main() as its own object so each port's executable can link it.
add_library(detector_firmware_main OBJECT app/firmware_main.cpp)
target_link_libraries(detector_firmware_main PUBLIC detector_core)
rig_firmware_flags(detector_firmware_main)

if(RIG_BOARD_BUILD)
  add_executable(lgmd-detector.elf $<TARGET_OBJECTS:detector_firmware_main>)
  target_link_libraries(lgmd-detector.elf PRIVATE detector_core)
  # Two QQVGA YUV422 DCMI buffers in SRAM; the static Detector (model and
  # state, ~58 KB) in CCM, which the DMA never needs (memory_budget.hpp).
  rig_board_image(lgmd-detector.elf FRAME_BUFFER_BYTES 76800
                  CCM_BSS_FROM "*firmware_main.cpp.obj")
else()
  add_executable(lgmd-detector $<TARGET_OBJECTS:detector_firmware_main>)
  target_link_libraries(lgmd-detector PRIVATE detector_core hal_host)
  rig_warnings(lgmd-detector)
  add_executable(lgmd-detector-budget app/budget_main.cpp)
  target_link_libraries(lgmd-detector-budget PRIVATE detector_core)
  rig_warnings(lgmd-detector-budget)
endif()
