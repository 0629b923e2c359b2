#pragma once
#include <string>

namespace openloop {
// The directory of the running executable ("." if unknown).
std::string self_directory();
}  // namespace openloop
