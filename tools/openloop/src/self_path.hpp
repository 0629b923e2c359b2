#pragma once
#include <string>

namespace tools::openloop {
// The directory of the running executable ("." if unknown).
std::string self_directory();
}  // namespace tools::openloop
