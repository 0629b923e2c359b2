# The wire faces every device emulator implements, and the bus router.
add_library(emulators_bus INTERFACE)
target_include_directories(emulators_bus INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
