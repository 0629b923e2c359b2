# rig/world: the Bullet world (vehicle, arena, obstacles, intruders) and the
# vehicle description loader. Bullet stays private: world.hpp does not
# include it, and rig_bullet alone chooses its precision.
find_package(yaml-cpp REQUIRED)
add_library(rig_world STATIC
  src/world_spec.cpp
  src/path.cpp
  src/vehicle_params_file.cpp
  src/convex_distance.cpp
  src/world.cpp)
target_include_directories(rig_world PUBLIC include)
target_link_libraries(rig_world PUBLIC Eigen3::Eigen PRIVATE rig_bullet yaml-cpp)
rig_warnings(rig_world)
