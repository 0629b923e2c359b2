# rig/plot: time series to PNG (OpenCV drawing) and the LGMD figure.
add_library(rig_plot STATIC src/time_series_plot.cpp src/lgmd_figure.cpp)
target_include_directories(rig_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rig_plot PUBLIC replay_csv ${OpenCV_LIBS})
target_include_directories(rig_plot SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
rig_warnings(rig_plot)
