# rig/openloop: the open-loop trial (detector firmware process + camera fed
# from a video + decoded USART -> lgmd-replay's CSV and plot).
add_library(openloop_stimulus STATIC src/replay_frame_source.cpp)
target_include_directories(openloop_stimulus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(openloop_stimulus PUBLIC emulators_camera replay_video)
rig_warnings(openloop_stimulus)
