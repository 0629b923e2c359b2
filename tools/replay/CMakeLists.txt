# tools/replay: the per-frame result CSV and its figure (shared with the
# open-loop tool), the video reader, and lgmd-replay (the paper's "video simulation").
add_library(replay_csv STATIC src/result_csv.cpp)
target_include_directories(replay_csv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(replay_csv PUBLIC lgmd rig_output)
rig_warnings(replay_csv)

add_library(replay_video STATIC src/video_source.cpp)
target_include_directories(replay_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(replay_video SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(replay_video PUBLIC ${OpenCV_LIBS} PRIVATE detector_core)
rig_warnings(replay_video)

add_library(replay_figure STATIC src/lgmd_figure.cpp)
target_link_libraries(replay_figure PUBLIC replay_csv rig_plot)
rig_warnings(replay_figure)

add_library(replay_app STATIC src/replay_options.cpp src/replay_run.cpp)
target_include_directories(replay_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(replay_app PUBLIC lgmd lgmd_params_yaml replay_csv replay_video replay_figure)
rig_warnings(replay_app)

add_executable(lgmd-replay src/replay_main.cpp)
target_link_libraries(lgmd-replay PRIVATE replay_app)
rig_warnings(lgmd-replay)
