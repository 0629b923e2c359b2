# Throughput of the decoders (Google Benchmark; prints figures, never a test):
#   build/bin/protocols_bench
if(RIG_BUILD_BENCHMARKS)
  add_executable(protocols_bench protocols_bench.cpp)
  target_link_libraries(protocols_bench PRIVATE protocols benchmark::benchmark)
  rig_warnings(protocols_bench)
endif()
