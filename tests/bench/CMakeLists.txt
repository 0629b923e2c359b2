# Benchmarks (Google Benchmark): build/bin/lgmd-bench prints figures; no timed tests.
add_executable(lgmd-bench lgmd_bench.cpp opencv_lgmd.cpp)
target_link_libraries(lgmd-bench PRIVATE lgmd stimgen benchmark::benchmark ${OpenCV_LIBS})
target_include_directories(lgmd-bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
rig_warnings(lgmd-bench)
