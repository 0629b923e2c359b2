# Tests mirror the source tree: tests/<folder>/ tests <folder>/. Each
# subfolder with a CMakeLists.txt joins; so does tests/bench (benchmarks).
#
# CTest labels:
#   unit     fast, self-contained (the README's test command runs these)
#   stimuli  read the public stimuli from LGMD_STIMULI_DIR (outside the repo)
#   trial    whole-system trials (firmware processes, rig)
#   socketcan  need vcan0 (run inside User-Mode Linux when the kernel has none)
#   board    need the board images (RIG_BOARD_IMAGES_DIR, or the environment
#            variable of that name at run time); whole_flight: the long ones
#   seed_sweep  the same trials over many seeds (not run under the sanitizers)
set(RIG_BOARD_IMAGES_DIR "${CMAKE_SOURCE_DIR}/build-arm/bin"
    CACHE PATH "Folder with the board images (scripts/board-size.sh builds them)")
file(GLOB _test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *)
list(SORT _test_dirs)
foreach(dir IN LISTS _test_dirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir}
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    if(dir STREQUAL "bench" AND NOT RIG_BUILD_BENCHMARKS)
      continue()
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()
