# Tests of the HAL ports, mirroring hal/.
add_subdirectory(host)
add_subdirectory(sensor_bus_can)
