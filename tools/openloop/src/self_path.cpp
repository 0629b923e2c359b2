// Host-only: where this executable lives (to find lgmd-detector beside it).
#include "self_path.hpp"

#include <unistd.h>

#include <climits>

namespace tools::openloop {

std::string self_directory() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string path(buf, static_cast<size_t>(n));
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

}  // namespace tools::openloop
