# rig/render: the detector camera's view of the World, ray cast on the CPU.
add_library(rig_render STATIC src/camera.cpp src/texture.cpp src/renderer.cpp)
target_include_directories(rig_render PUBLIC include)
target_link_libraries(rig_render PUBLIC rig_world Eigen3::Eigen opencv_core Threads::Threads)
rig_warnings(rig_render)
