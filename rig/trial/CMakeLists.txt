# rig/trial: one whole-system trial: the loop, outcome, verdict, outputs.
add_library(rig_trial_report STATIC src/verdict.cpp src/timeline.cpp src/plots.cpp)
target_include_directories(rig_trial_report PUBLIC include)
target_link_libraries(rig_trial_report PUBLIC rig_scenario PRIVATE rig_json rig_plot rig_output_png ${OpenCV_LIBS})
rig_warnings(rig_trial_report)

add_library(rig_trial STATIC
  src/world_from_scenario.cpp
  src/motor_harness.cpp
  src/fc_peripherals.cpp
  src/bus_fault_injector.cpp
  src/detector_camera_port.cpp
  src/detector_peripherals.cpp
  src/mission_console.cpp
  src/fc_bench.cpp
  src/detector_bench.cpp
  src/trial_outputs.cpp
  src/observers.cpp
  src/quantum_loop.cpp
  src/realtime_loop.cpp
  src/link_faults.cpp
  src/radio_air_path.cpp
  src/sensor_fault_injector.cpp
  src/camera_fault_injector.cpp
  src/process_fault_injector.cpp
  src/param_upload.cpp
  src/link_tap.cpp
  src/trial_runner.cpp)
target_include_directories(rig_trial PUBLIC include)
# The board's pin-out (chip selects, radio CE/IRQ) from the STM32F4 port's
# parameter table, a hardware-free header (as tests/board uses it).
target_include_directories(rig_trial PRIVATE ${CMAKE_SOURCE_DIR}/hal/stm32f4/include)
target_link_libraries(rig_trial PUBLIC rig_trial_report rig_world rig_process rig_endpoint rig_board rig_lockstep rig_links rig_output_png
  rig_sensor_bus rig_telemetry_out rig_render emulators_camera emulator_mpu6050 emulator_px4flow
  emulator_ranger emulator_nrf24l01 emulator_esc_motor lgmd fc_core detector_core ${OpenCV_LIBS})
rig_warnings(rig_trial)
