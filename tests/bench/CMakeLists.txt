# Benchmarks (Google Benchmark): build/bin/lgmd-bench prints figures; no timed tests.
add_executable(lgmd-bench lgmd_bench.cpp opencv_lgmd.cpp)
target_link_libraries(lgmd-bench PRIVATE lgmd stimgen benchmark::benchmark ${OpenCV_LIBS})
target_include_directories(lgmd-bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
rig_warnings(lgmd-bench)

# The JSON report is all that goes to stdout (the agreement check prints on
# stderr), so it parses strictly.
add_test(NAME bench.json_report_is_json
         COMMAND bash -o pipefail -c "\"$<TARGET_FILE:lgmd-bench>\" --benchmark_format=json --benchmark_filter=^lgmd/99x72$ --benchmark_min_time=0.01 | python3 \"${PROJECT_SOURCE_DIR}/tests/support/scripts/strict_json.py\" -")
set_tests_properties(bench.json_report_is_json PROPERTIES LABELS unit TIMEOUT 120)
