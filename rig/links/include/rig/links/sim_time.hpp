#pragma once
// Simulated time on a link, in nanoseconds. A byte at 115200 baud lasts
// 86805.55... ns, so microseconds (emulators::bus::TimeUs) would drift by
// up to half a microsecond per byte; the model keeps nanoseconds and the
// caller converts at its edges.
#include <cstdint>
#include <string>

namespace rig::links {

using TimeNs = uint64_t;

constexpr TimeNs kNsPerUs = 1'000;
constexpr TimeNs kNsPerSecond = 1'000'000'000;

constexpr TimeNs ns_from_us(uint64_t us) { return us * kNsPerUs; }

// "SECONDS.NNNNNNNNN" (nine decimals, no rounding): the time field of the
// link log, chosen so that text comparison of logs is exact.
std::string format_seconds(TimeNs t_ns);

}  // namespace rig::links
