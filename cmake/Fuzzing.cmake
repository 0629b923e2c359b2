# The fuzzing build (-DRIG_FUZZ=ON, clang++): libFuzzer executables under
# ASan + UBSan. protocols/ has one per decoder; the input loaders (scenario,
# vehicle, lgmd parameters) add theirs with rig_fuzzer(). All join the
# `fuzzers` target that scripts/fuzz.sh builds.
if(NOT TARGET fuzzers)
  add_custom_target(fuzzers)
endif()

# Instruments a library that a fuzzer links, so coverage reaches into it.
function(rig_fuzz_instrument target)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                           -fno-sanitize-recover=all -g)
endfunction()

# rig_fuzzer(NAME SOURCE LIBRARY...): bin/NAME from SOURCE.
function(rig_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
                                         -fno-sanitize-recover=all -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(fuzzers ${name})
endfunction()
