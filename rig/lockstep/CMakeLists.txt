# rig/lockstep: the lockstep scheduler as plain logic (no processes, no I/O):
# the trial's quantum clock over physics steps, each firmware endpoint's
# grant ledger (sequences, grant-ahead, Done checks) and wall deadlines over an
# injected clock. rig/process moves the messages; this decides.
add_library(rig_lockstep STATIC src/quantum_clock.cpp src/grant_ledger.cpp)
target_include_directories(rig_lockstep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rig_lockstep PUBLIC protocols)
rig_warnings(rig_lockstep)
