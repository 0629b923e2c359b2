# Tests of rig/render (unit) and its benchmark, rig-render-bench.
add_executable(rig_render_test camera_test.cpp texture_test.cpp renderer_test.cpp)
target_link_libraries(rig_render_test PRIVATE rig_render opencv_imgproc GTest::gtest_main)
rig_warnings(rig_render_test)
gtest_discover_tests(rig_render_test PROPERTIES LABELS unit)

# Prints the cost per frame at 99x72 and 160x120 for a typical arena scene:
#   build/bin/rig-render-bench
if(RIG_BUILD_BENCHMARKS)
  add_executable(rig-render-bench render_bench.cpp)
  target_link_libraries(rig-render-bench PRIVATE rig_render benchmark::benchmark)
  rig_warnings(rig-render-bench)
endif()

# A PNG of the typical scene, for a person to look at (not a test):
#   build/bin/rig-render-snapshot out.png [width height]
add_executable(rig-render-snapshot render_snapshot.cpp)
target_link_libraries(rig-render-snapshot PRIVATE rig_render opencv_imgcodecs)
rig_warnings(rig-render-snapshot)
