#include "rig/device/baud.hpp"

#include <algorithm>
#include <array>

namespace rig::device {

namespace {
constexpr std::array<uint32_t, 9> kSupported = {9600,   19200,  38400,  57600, 115200,
                                                230400, 460800, 500000, 921600};
constexpr std::array<uint32_t, 8> kProbeOrder = {115200, 57600,  230400, 460800,
                                                 921600, 9600,   19200,  38400};
static_assert(std::is_sorted(kSupported.begin(), kSupported.end()));
}  // namespace

std::span<const uint32_t> supported_bauds() { return kSupported; }
std::span<const uint32_t> probe_bauds() { return kProbeOrder; }

bool is_supported_baud(uint32_t baud) {
  return std::binary_search(kSupported.begin(), kSupported.end(), baud);
}

}  // namespace rig::device
