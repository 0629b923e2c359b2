#pragma once
// Option parsing shared by the bring-up commands: positional words and
// --name VALUE pairs, each value checked where it is read.
#include <cstdint>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace rig::bringup::detail {

struct Arguments {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
};

// False with error set on an unknown option or a missing value.
inline bool split_arguments(const std::vector<std::string>& args, const std::set<std::string>& known,
                            Arguments& out, std::string& error) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) == 0) {
      if (!known.count(a)) {
        error = "unknown option '" + a + "'";
        return false;
      }
      if (i + 1 >= args.size()) {
        error = a + " needs a value";
        return false;
      }
      out.options[a] = args[++i];
    } else {
      out.positional.push_back(a);
    }
  }
  return true;
}

inline std::optional<double> parse_number(const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || !(v >= lo && v <= hi)) return std::nullopt;
  return v;
}

}  // namespace rig::bringup::detail
