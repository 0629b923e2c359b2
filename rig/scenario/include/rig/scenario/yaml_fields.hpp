#pragma once
// Reading a human-written YAML document against a schema, with every error
// naming the file, the line and the field path ("obstacles[2].size_m").
//
// A Fields object wraps one mapping. Each get_* marks its key as known;
// finish() reports every key nobody asked for (a typo such as "duraton_s"
// must not be silently ignored). Errors accumulate so that a user fixing a
// file sees all of its mistakes at once.
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace rig::scenario {

struct Diagnostics {
  std::vector<std::string> errors;
  bool ok() const { return errors.empty(); }
  std::string joined() const;  // one error per line
};

class Fields {
 public:
  Fields(const YAML::Node& map, std::string file, std::string path, Diagnostics& diag);

  bool has(const std::string& key) const;
  // Required and optional scalars; range checks are inclusive.
  double get_number(const std::string& key, double min, double max);
  std::optional<double> opt_number(const std::string& key, double min, double max);
  double number_or(const std::string& key, double fallback, double min, double max);
  long long get_integer(const std::string& key, long long min, long long max);
  long long integer_or(const std::string& key, long long fallback, long long min, long long max);
  // 0..2^64-1 in decimal digits, what --seed takes (parse_u64).
  uint64_t unsigned_or(const std::string& key, uint64_t fallback);
  bool bool_or(const std::string& key, bool fallback);
  std::string get_string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  // One of `allowed`; the error lists them.
  std::string get_choice(const std::string& key, const std::vector<std::string>& allowed);
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed);
  // A list of strings, each one of `allowed` (any string when empty).
  std::vector<std::string> string_list(const std::string& key,
                                       const std::vector<std::string>& allowed);
  // [x, y, z] with each component in [min, max].
  std::array<double, 3> get_vec3(const std::string& key, double min, double max);
  std::optional<std::array<double, 3>> opt_vec3(const std::string& key, double min, double max);

  // Sub-mappings and sequences of mappings.
  std::optional<Fields> opt_map(const std::string& key);
  // Absent -> empty; more than `max_items` -> an error and empty.
  std::vector<Fields> seq_of_maps(const std::string& key, size_t max_items = 1000);

  // The raw node (marked known), for a field another module's loader reads;
  // an undefined node when absent.
  YAML::Node node(const std::string& key);

  void error(const std::string& key, const std::string& message);
  // The same at a line inside the field's value (an entry of a nested map
  // read by another module's loader): "file:LINE: path.key: message".
  void error_at(const YAML::Mark& mark, const std::string& key, const std::string& message);
  // Reports unknown keys; call once after reading every field.
  void finish();

  const std::string& file() const { return file_; }
  std::string where(const std::string& key) const;  // "file:line: field"

 private:
  std::optional<YAML::Node> lookup(const std::string& key);
  std::string field_path(const std::string& key) const;

  YAML::Node map_;
  std::string file_;
  std::string path_;
  Diagnostics* diag_;
  std::set<std::string> known_;
};

// A scenario file is at most this big (the shipped ones are under 2 KB).
inline constexpr size_t kMaxScenarioFileBytes = 1024 * 1024;

// Parses `path` (lgmd/yaml/yaml_input.hpp: a regular file of at most
// kMaxScenarioFileBytes, nesting bounded, duplicate keys refused); on any
// error or a non-mapping root, adds the error and returns nullopt.
std::optional<YAML::Node> load_yaml_file(const std::string& path, Diagnostics& diag);
// The same on text already read; `path` names it in errors.
std::optional<YAML::Node> parse_yaml_text(const std::string& text, const std::string& path, Diagnostics& diag);

// Decimal digits only, at most `max`: how the command line and a scenario
// both read a seed.
bool parse_u64(const std::string& text, uint64_t max, uint64_t& out);

}  // namespace rig::scenario
