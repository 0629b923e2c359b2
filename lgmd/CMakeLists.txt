# lgmd: the C-LGMD model library (portable: board and host), its host-only
# YAML parameter loader, and the detector firmware (lgmd/detector, its own owner).
add_library(lgmd STATIC src/model.cpp src/params.cpp src/escape.cpp)
target_include_directories(lgmd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
rig_firmware_flags(lgmd)
# The row loops are written for the vectoriser; -O2's "very cheap" cost model
# leaves most of them scalar.
target_compile_options(lgmd PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

if(NOT RIG_BOARD_BUILD AND NOT RIG_FUZZ)
  add_subdirectory(yaml)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/detector/CMakeLists.txt)
  add_subdirectory(detector)
endif()
