# protocols: wire formats only. No I/O, no heap, no exceptions; builds for
# the board and the host alike. Every .cpp in src/ is part of the library.
file(GLOB _protocol_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(protocols STATIC ${_protocol_sources})
target_include_directories(protocols PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
rig_firmware_flags(protocols)

# Fuzzing build (-DRIG_FUZZ=ON, CMAKE_CXX_COMPILER=clang++): one libFuzzer
# executable per decoder, fuzz/fuzz_<decoder>.cpp -> bin/fuzz_<decoder>.
# The library is instrumented too (fuzzer-no-link), so coverage reaches into
# the decoders; ASan and UBSan turn any overflow or UB into a crash.
if(RIG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RIG_FUZZ needs clang++ (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ (found ${CMAKE_CXX_COMPILER_ID})")
  endif()
  set(_sanitizers address,undefined)
  target_compile_options(protocols PRIVATE -fsanitize=fuzzer-no-link,${_sanitizers}
                                           -fno-sanitize-recover=all -g)
  file(GLOB _fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.cpp)
  foreach(src IN LISTS _fuzzers)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE protocols)
    rig_warnings(${name})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${_sanitizers}
                                           -fno-sanitize-recover=all -g)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,${_sanitizers})
    list(APPEND _fuzz_targets ${name})
  endforeach()
  add_dependencies(fuzzers ${_fuzz_targets})
endif()
