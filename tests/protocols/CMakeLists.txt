# Unit tests of protocols/, one folder per wire format (mirroring
# protocols/include/protocols/<part>.hpp). Golden vectors are read from
# fixtures/golden/ through RIG_GOLDEN_DIR, so a change of a wire format breaks
# a test until fixtures/golden/make_golden.py and the files change with it.
set(RIG_GOLDEN_DIR "${CMAKE_SOURCE_DIR}/fixtures/golden" CACHE PATH
    "Folder with the golden protocol vectors (fixtures/golden)")

# protocols_test(<name> [sources...]): <name>.cpp unless sources are given.
function(protocols_test name)
  set(sources ${ARGN})
  if(NOT sources)
    set(sources ${name}.cpp)
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE protocols GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/common)
  target_compile_definitions(${name} PRIVATE RIG_GOLDEN_DIR="${RIG_GOLDEN_DIR}")
  rig_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS unit)
endfunction()

file(GLOB _parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *)
list(SORT _parts)
foreach(part IN LISTS _parts)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${part}
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
