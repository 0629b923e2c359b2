# rig/output: how every tool and the rig write an output file without
# clobbering what the path points at (output_file.hpp), and PNGs through it.
add_library(rig_output STATIC src/output_file.cpp src/log_file.cpp)
target_include_directories(rig_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
rig_warnings(rig_output)

add_library(rig_output_png STATIC src/png_file.cpp)
target_include_directories(rig_output_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(rig_output_png SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rig_output_png PUBLIC rig_output ${OpenCV_LIBS})
rig_warnings(rig_output_png)
