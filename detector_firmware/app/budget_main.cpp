// Prints where the detector board's RAM goes (detector/memory_budget.hpp).
#include <cstdio>

#include "detector/memory_budget.hpp"

int main() {
  using namespace detector::budget;
  std::printf("detector RAM budget (STM32F407, %zu KiB)\n", kRamBytes / 1024);
  std::printf("  DCMI frame buffers  2 x %ux%u YUV422 = %7zu bytes (in %zu KiB DMA SRAM)\n",
              unsigned{detector::kCameraWidth}, unsigned{detector::kCameraHeight},
              kFrameBuffersBytes, kDmaSramBytes / 1024);
  std::printf("  lgmd::Model (<=160x120, runs 99x72) = %7zu bytes\n", kModelBytes);
  std::printf("  Detector (model + <=128x96 input + link queue + state) = %zu bytes (in %zu KiB CCM)\n",
              kDetectorBytes, kCcmBytes / 1024);
  std::printf("  reserve (stack, libc, drivers)      = %7zu bytes\n", kReserveBytes);
  std::printf("  total                               = %7zu bytes of %zu (%.1f %%), %zu free\n",
              kTotalBytes, kRamBytes, 100.0 * double(kTotalBytes) / double(kRamBytes),
              kRamBytes - kTotalBytes);
  return 0;
}
