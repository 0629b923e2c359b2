add_executable(camera_shm_test camera_shm_test.cpp)
target_link_libraries(camera_shm_test PRIVATE protocols GTest::gtest_main)
rig_warnings(camera_shm_test)
gtest_discover_tests(camera_shm_test PROPERTIES LABELS unit)
