# Tests of the HAL ports, mirroring hal/.
add_subdirectory(host)
