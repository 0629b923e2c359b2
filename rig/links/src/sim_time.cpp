#include "rig/links/sim_time.hpp"

#include <cstdio>

namespace rig::links {

std::string format_seconds(TimeNs t_ns) {
  char text[32];
  std::snprintf(text, sizeof text, "%llu.%09llu",
                static_cast<unsigned long long>(t_ns / kNsPerSecond),
                static_cast<unsigned long long>(t_ns % kNsPerSecond));
  return text;
}

}  // namespace rig::links
