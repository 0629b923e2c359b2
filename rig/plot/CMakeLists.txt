# rig/plot: time series to PNG (OpenCV drawing).
add_library(rig_plot STATIC src/time_series_plot.cpp)
target_include_directories(rig_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rig_plot PUBLIC rig_output_png ${OpenCV_LIBS})
target_include_directories(rig_plot SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
rig_warnings(rig_plot)
