# tools/openloop: the open-loop trial (detector firmware process + camera fed
# from a video + decoded USART -> lgmd-replay's CSV and plot).
add_library(openloop_stimulus STATIC src/replay_frame_source.cpp src/result_rows.cpp)
target_include_directories(openloop_stimulus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(openloop_stimulus PUBLIC emulators_camera replay_video replay_csv protocols)
rig_warnings(openloop_stimulus)

add_library(openloop_app STATIC src/openloop_options.cpp src/openloop_run.cpp src/self_path.cpp)
target_include_directories(openloop_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(openloop_app PUBLIC openloop_stimulus rig_process rig_trial rig_sensor_bus
                                          lgmd_params_yaml rig_plot replay_app detector_core)
rig_warnings(openloop_app)

add_executable(lgmd-openloop src/openloop_main.cpp)
target_link_libraries(lgmd-openloop PRIVATE openloop_app)
rig_warnings(lgmd-openloop)
add_dependencies(lgmd-openloop lgmd-detector)
