#pragma once
// The detector board's pin-out: which HAL peripheral carries which device.
// One place, read by the firmware (DetectorParams' defaults) and by whoever
// wires a board for it (the rig's detector bench, the STM32F4 port).
//
//   USART1  result link to the FC, 115200 8N1, TX (protocols/detector_link.hpp)
//   I2C2    SCCB to the OV7670 camera
//   DCMI    the camera's pixel port (DMA2 stream 1 on the board)
#include <cstdint>

#include "protocols/detector_link.hpp"

namespace detector::pinout {

constexpr uint8_t kLinkUsart = 1;
constexpr uint32_t kLinkBaud = protocols::kDetectorLinkBaud;
constexpr uint8_t kSccbI2c = 2;

}  // namespace detector::pinout
