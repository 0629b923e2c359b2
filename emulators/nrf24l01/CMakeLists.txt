# nRF24L01 radio emulator: SPI command/register face, CE/IRQ pins, and a
# ground-station sink that receives the transmitted payloads with timestamps.
add_library(emulator_nrf24l01 STATIC src/nrf24l01_emulator.cpp)
target_include_directories(emulator_nrf24l01 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(emulator_nrf24l01 PUBLIC emulators_bus)
rig_warnings(emulator_nrf24l01)
