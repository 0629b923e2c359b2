# The OV7670 camera emulator (SCCB register file, what it streams) and the
# video stimulus injector that fills the detector's DCMI port.
add_library(emulators_camera STATIC
  src/ov7670.cpp
  src/pixel_encoder.cpp
  src/frame_source.cpp
  src/stimulus_injector.cpp)
target_include_directories(emulators_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(emulators_camera PUBLIC emulators_bus ${OpenCV_LIBS})
target_include_directories(emulators_camera SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
rig_warnings(emulators_camera)
