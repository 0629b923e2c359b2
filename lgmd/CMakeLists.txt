# lgmd: the C-LGMD model library (portable: board and host), its host-only
# YAML parameter loader. The detector firmware that flies it is detector_firmware/.
add_library(lgmd STATIC src/model.cpp src/params.cpp src/escape.cpp)
target_include_directories(lgmd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lgmd PUBLIC protocols)
rig_firmware_flags(lgmd)
# The row loops are written for the vectoriser; -O2's "very cheap" cost model
# leaves most of them scalar.
target_compile_options(lgmd PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

if(NOT RIG_BOARD_BUILD)
  add_subdirectory(yaml)  # in a fuzzing build too: the parameter loader is fuzzed
endif()

# Board build only: a probe that links one lgmd::Model configured for 99x72,
# measured by .ci/steps/20-lgmd-board-size.sh (arm-none-eabi-size).
if(RIG_BOARD_BUILD)
  add_executable(lgmd-size-probe probe/size_probe.cpp)
  target_link_libraries(lgmd-size-probe PRIVATE lgmd)
  target_link_options(lgmd-size-probe PRIVATE --specs=nosys.specs -Wl,--gc-sections
                      -Wl,-Map=$<TARGET_FILE:lgmd-size-probe>.map)
  rig_firmware_flags(lgmd-size-probe)
endif()
