# rig/board: a board image (.elf) running in the STM32F407 emulator as a
# firmware endpoint of lockstep trials, with adapters from the emulator's
# byte-level bus far sides to the rig's register-level device emulators.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(rig_board STATIC src/board_endpoint.cpp src/bxcan_far_side.cpp src/dcmi_camera_feed.cpp
            src/i2c_target_devices.cpp src/image_digest.cpp src/quantum_worker.cpp src/spi_devices.cpp)
target_include_directories(rig_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(rig_board PUBLIC rig_endpoint emulator_stm32f4 emulators_bus Threads::Threads PRIVATE OpenSSL::Crypto)
rig_warnings(rig_board)
