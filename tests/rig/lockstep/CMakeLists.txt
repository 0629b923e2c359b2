# rig/lockstep: the scheduler's logic without processes.
add_executable(rig_lockstep_test quantum_clock_test.cpp grant_ledger_test.cpp)
target_link_libraries(rig_lockstep_test PRIVATE rig_lockstep GTest::gtest_main)
rig_warnings(rig_lockstep_test)
gtest_discover_tests(rig_lockstep_test PROPERTIES LABELS unit)
