#pragma once
// Reading a YAML file that may come from anyone (a scenario, the vehicle or
// parameter file a scenario names): bounded before it is parsed, strict
// where YAML is lax, and never echoed back.
//
// - read_file: only a regular file, at most `max_bytes` (a device such as
//   /dev/zero, a FIFO or a folder is refused before anything is read);
// - parse: nesting deeper than `max_depth` is refused before the parser
//   sees it (the parser would recurse once per level), and a mapping that
//   gives a key twice is an error at the second one (YAML parsers keep the
//   first silently);
// - shown: what an error may quote of a file: a key or value that looks
//   like a name or a number, never a line of some other file.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lgmd::yaml_input {

inline constexpr int kMaxDepth = 32;

// False with `error` (why, without the path) when `path` is not a readable regular
// file of at most `max_bytes`.
bool read_file(const std::string& path, size_t max_bytes, std::string& text, std::string& error);

// The document in `text`, or nullopt with every problem appended to
// `errors` as "SOURCE:LINE: why".
std::optional<YAML::Node> parse(const std::string& text, const std::string& source, int max_depth,
                                std::vector<std::string>& errors);

// 's' when `s` is a plausible key or value (letters, digits, _ . + - and
// at most 40 of them); otherwise a placeholder saying it is not shown.
std::string shown(std::string_view s);

}  // namespace lgmd::yaml_input
