#pragma once
// The SHA-256 of a board image file, so that a verdict names exactly which
// image flew.
#include <optional>
#include <string>

namespace rig::board {

// Lower-case hex; nullopt with error naming the file when it cannot be read.
std::optional<std::string> sha256_hex_of_file(const std::string& path, std::string& error);

}  // namespace rig::board
