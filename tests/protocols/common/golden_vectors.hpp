#pragma once
// Reads the golden vectors in fixtures/golden/ (written by make_golden.py):
//   *.hex      "<name> <hex byte> <hex byte> ..." per line, '#' comments
//   *.candump  "# vector: <name>" then candump -L lines until the next one
// A malformed file fails the test with the file, line and what was wrong.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace golden {

inline std::string path(const std::string& file) { return std::string(RIG_GOLDEN_DIR) + "/" + file; }

inline std::map<std::string, std::vector<uint8_t>> load_hex(const std::string& file) {
  std::map<std::string, std::vector<uint8_t>> vectors;
  std::ifstream in(path(file));
  if (!in) {
    ADD_FAILURE() << "cannot open golden file " << path(file) << " (RIG_GOLDEN_DIR)";
    return vectors;
  }
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, byte;
    fields >> name;
    std::vector<uint8_t> bytes;
    while (fields >> byte) {
      if (byte.size() != 2 || byte.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
        ADD_FAILURE() << path(file) << ":" << line_no << ": '" << byte << "' is not a hex byte";
        return {};
      }
      bytes.push_back(static_cast<uint8_t>(std::stoul(byte, nullptr, 16)));
    }
    if (!vectors.emplace(name, bytes).second)
      ADD_FAILURE() << path(file) << ":" << line_no << ": vector '" << name << "' defined twice";
  }
  return vectors;
}

inline std::map<std::string, std::vector<std::string>> load_candump(const std::string& file) {
  std::map<std::string, std::vector<std::string>> vectors;
  std::ifstream in(path(file));
  if (!in) {
    ADD_FAILURE() << "cannot open golden file " << path(file) << " (RIG_GOLDEN_DIR)";
    return vectors;
  }
  const std::string marker = "# vector: ";
  std::string line, current;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.rfind(marker, 0) == 0) {
      current = line.substr(marker.size());
      vectors[current];
    } else if (!line.empty() && line[0] != '#') {
      if (current.empty()) {
        ADD_FAILURE() << path(file) << ":" << line_no << ": frame before the first '# vector:' line";
        return {};
      }
      vectors[current].push_back(line);
    }
  }
  return vectors;
}

// The vector named name, or an empty one and a test failure naming it.
template <class Map>
typename Map::mapped_type get(const Map& vectors, const std::string& name) {
  const auto it = vectors.find(name);
  if (it == vectors.end()) {
    ADD_FAILURE() << "golden vector '" << name << "' missing";
    return {};
  }
  return it->second;
}

}  // namespace golden
