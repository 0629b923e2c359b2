# The C-LGMD hardware-in-the-loop rig.
#
# One tree, two kinds of build:
#   host  (default): firmware host builds, emulators, rig, tools, tests, benchmarks
#   board (-DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-arm-none-eabi.cmake):
#         the portable libraries and the two firmware images for the STM32F407
# Each top-level folder owns one job (docs/architecture.md, "Layout").
cmake_minimum_required(VERSION 3.25)
project(lgmd_rig VERSION 0.1.0 LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# No fused multiply-add unless the source asks for one: the Cortex-M4F has
# VFMA.F32 and GCC contracts a*b+c into it by default, where x86-64 without
# FMA cannot, so the board image's C-LGMD potentials differed from the host
# build's in the last bit (la.avi frame 33). With contraction off both builds
# round every product, and the detector image's results equal the host's
# frame for frame (tests/tools/openloop, openloop_board_stimuli).
add_compile_options(-ffp-contract=off)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(ProjectWarnings)   # rig_warnings(target), rig_firmware_flags(target)

# True when this is the arm-none-eabi board build (set by the toolchain file).
if(RIG_BOARD_BUILD)
  message(STATUS "lgmd_rig: board build for ${RIG_BOARD_MCU}")
else()
  set(RIG_BOARD_BUILD OFF)
endif()

# Public research stimuli live outside the repository (a clone stands alone);
# tests that read them carry the CTest label "stimuli".
set(LGMD_STIMULI_DIR "${CMAKE_SOURCE_DIR}/../shared/data/lgmd-stimuli"
    CACHE PATH "Folder with the public LGMD stimuli (da.avi, la.avi, ...)")

option(RIG_BUILD_TESTS "Build the unit and trial tests" ON)
option(RIG_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(RIG_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)

if(NOT RIG_BOARD_BUILD AND NOT RIG_FUZZ)
  include(HostDependencies)  # OpenCV, Eigen3, Bullet (one precision), GTest, benchmark
endif()

# Order follows the dependency rule (docs/architecture.md, "Include rules"):
# protocols <- hal <- lgmd <- firmwares; emulators <- rig <- tools.
# A fuzzing build (clang, -DRIG_FUZZ=ON) holds only the decoders and loaders under fuzz.
set(_rig_folders protocols hal lgmd detector_firmware emulators fc_firmware rig tools)
if(RIG_FUZZ)
  include(Fuzzing)  # rig_fuzzer(), the `fuzzers` target
  set(_rig_folders protocols lgmd detector_firmware rig)  # the decoders and the input loaders
endif()
foreach(dir IN LISTS _rig_folders)
  add_subdirectory(${dir})
endforeach()

if(NOT RIG_BOARD_BUILD AND RIG_BUILD_TESTS AND NOT RIG_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()
