# rig/world: the Bullet world (vehicle, arena, obstacles, intruders) and the
# vehicle description loader. Bullet stays private: world.hpp does not
# include it, and rig_bullet alone chooses its precision.
find_package(yaml-cpp REQUIRED)
if(RIG_FUZZ)  # the vehicle loader alone (no Bullet in a fuzzing build)
  find_package(Eigen3 REQUIRED NO_MODULE)
  add_library(rig_vehicle_file STATIC src/vehicle_params_file.cpp)
  target_include_directories(rig_vehicle_file PUBLIC include)
  target_link_libraries(rig_vehicle_file PUBLIC Eigen3::Eigen PRIVATE yaml_input yaml-cpp)
  rig_fuzz_instrument(rig_vehicle_file)
  rig_fuzzer(fuzz_vehicle fuzz/fuzz_vehicle.cpp rig_vehicle_file)
  return()
endif()
add_library(rig_world STATIC
  src/world_spec.cpp
  src/path.cpp
  src/vehicle_params_file.cpp
  src/convex_distance.cpp
  src/world.cpp)
target_include_directories(rig_world PUBLIC include)
target_link_libraries(rig_world PUBLIC Eigen3::Eigen PRIVATE rig_bullet yaml_input yaml-cpp)
rig_warnings(rig_world)
