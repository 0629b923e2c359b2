# tools/stimgen: deterministic synthetic LGMD stimuli (looming, receding,
# translating, flicker, pan) and the lgmd-stimgen tool.
add_library(stimgen STATIC src/stimulus.cpp src/stimgen_options.cpp)
target_include_directories(stimgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(stimgen SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(stimgen PUBLIC ${OpenCV_LIBS} PRIVATE rig_output_png)
rig_warnings(stimgen)

add_executable(lgmd-stimgen src/stimgen_main.cpp)
target_link_libraries(lgmd-stimgen PRIVATE stimgen)
rig_warnings(lgmd-stimgen)
