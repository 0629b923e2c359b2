# rig_sensor_bus: the rig's server for the firmwares' tunnelled I2C/SPI/GPIO
# transactions (protocols/sensor_bus.hpp), routing them to the register-level
# emulators, with fault knobs and a candump -L log. Transport-agnostic: the
# frames come and go through FrameSink; rig/process owns the sockets.
file(GLOB _sensor_bus_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rig_sensor_bus STATIC ${_sensor_bus_sources})
target_include_directories(rig_sensor_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rig_sensor_bus PUBLIC protocols emulators_bus)
rig_warnings(rig_sensor_bus)
