#pragma once
// Where the detector's RAM goes on the STM32F407 (192 KiB: 112 + 16 KiB SRAM
// that the DMA reaches, and 64 KiB core-coupled memory that it does not).
// The DCMI's double buffer must sit in DMA-reachable SRAM; the model can sit
// anywhere. Checked at compile time; `lgmd-detector-budget` prints it.
#include <cstddef>

#include "detector/detector.hpp"
#include "detector/ov7670_setup.hpp"
#include "lgmd/model.hpp"

namespace detector::budget {

constexpr size_t kRamBytes = 192 * 1024;
constexpr size_t kDmaSramBytes = 128 * 1024;
constexpr size_t kCcmBytes = 64 * 1024;
// QQVGA YUV422, two buffers (DCMI double-buffer mode: the DMA fills one while
// the firmware reads the other).
constexpr size_t kFrameBufferBytes = size_t{kCameraWidth} * kCameraHeight * 2;
constexpr size_t kFrameBuffersBytes = 2 * kFrameBufferBytes;
// The model (two luminance frames of its 160x120 maximum + row buffers), the
// down-sampled input and the link queue: all inside Detector.
constexpr size_t kModelBytes = sizeof(lgmd::Model);
constexpr size_t kDetectorBytes = sizeof(Detector);
// Stack, libc and the port's drivers: a generous allowance.
constexpr size_t kReserveBytes = 16 * 1024;
constexpr size_t kTotalBytes = kFrameBuffersBytes + kDetectorBytes + kReserveBytes;

static_assert(kFrameBuffersBytes <= kDmaSramBytes, "DCMI buffers must fit DMA-reachable SRAM");
static_assert(kTotalBytes <= kRamBytes, "model and frame buffers must fit the STM32F407's RAM");
// The board image puts the static Detector (firmware_main.cpp) in CCM.
static_assert(kDetectorBytes + 1024 <= kCcmBytes, "the Detector must fit the 64 KiB CCM");

}  // namespace detector::budget
