#include "rig/scenario/yaml_fields.hpp"

#include <cmath>
#include <sstream>

#include "lgmd/yaml/yaml_input.hpp"

namespace rig::scenario {

std::string Diagnostics::joined() const {
  std::string out;
  for (const auto& e : errors) {
    out += e;
    out += '\n';
  }
  return out;
}

namespace {
std::string line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return "?";
  return std::to_string(mark.line + 1);  // yaml-cpp counts lines from 0
}

std::string range_text(double min, double max) {
  std::ostringstream os;
  os << "[" << min << ", " << max << "]";
  return os.str();
}
}  // namespace

Fields::Fields(const YAML::Node& map, std::string file, std::string path, Diagnostics& diag)
    : map_(map), file_(std::move(file)), path_(std::move(path)), diag_(&diag) {
  if (!map_.IsMap()) {
    diag_->errors.push_back(file_ + ":" + line_of(map_) + ": " +
                            (path_.empty() ? std::string("document") : path_) +
                            ": expected a mapping of key: value");
  }
}

std::string Fields::field_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string Fields::where(const std::string& key) const {
  const YAML::Node node = map_.IsMap() ? map_[key] : YAML::Node();
  const std::string line = node.IsDefined() ? line_of(node) : line_of(map_);
  return file_ + ":" + line + ": " + field_path(key);
}

void Fields::error(const std::string& key, const std::string& message) {
  diag_->errors.push_back(where(key) + ": " + message);
}

void Fields::error_at(const YAML::Mark& mark, const std::string& key, const std::string& message) {
  const std::string line = mark.is_null() ? "?" : std::to_string(mark.line + 1);
  diag_->errors.push_back(file_ + ":" + line + ": " + field_path(key) + ": " + message);
}

bool Fields::has(const std::string& key) const {
  return map_.IsMap() && map_[key].IsDefined() && !map_[key].IsNull();
}

std::optional<YAML::Node> Fields::lookup(const std::string& key) {
  known_.insert(key);
  if (!has(key)) return std::nullopt;
  return map_[key];
}

YAML::Node Fields::node(const std::string& key) {
  const std::optional<YAML::Node> n = lookup(key);
  return n ? *n : YAML::Node(YAML::NodeType::Undefined);
}

std::optional<double> Fields::opt_number(const std::string& key, double min, double max) {
  const std::optional<YAML::Node> node = lookup(key);
  if (!node) return std::nullopt;
  if (!node->IsScalar()) {
    error(key, "expected a number");
    return std::nullopt;
  }
  double value = 0;
  if (!YAML::convert<double>::decode(*node, value) || !std::isfinite(value)) {
    error(key, "expected a number, got '" + node->Scalar() + "'");
    return std::nullopt;
  }
  if (value < min || value > max) {
    error(key, node->Scalar() + " is outside " + range_text(min, max));
    return std::nullopt;
  }
  return value;
}

double Fields::get_number(const std::string& key, double min, double max) {
  if (!has(key)) {
    known_.insert(key);
    error(key, "missing (a number in " + range_text(min, max) + ")");
    return min;
  }
  return opt_number(key, min, max).value_or(min);
}

double Fields::number_or(const std::string& key, double fallback, double min, double max) {
  if (!has(key)) {
    known_.insert(key);
    return fallback;
  }
  return opt_number(key, min, max).value_or(fallback);
}

long long Fields::integer_or(const std::string& key, long long fallback, long long min,
                             long long max) {
  const std::optional<YAML::Node> node = lookup(key);
  if (!node) return fallback;
  long long value = 0;
  if (!node->IsScalar() || !YAML::convert<long long>::decode(*node, value)) {
    error(key, "expected an integer");
    return fallback;
  }
  if (value < min || value > max) {
    error(key, std::to_string(value) + " is outside [" + std::to_string(min) + ", " +
                   std::to_string(max) + "]");
    return fallback;
  }
  return value;
}

bool parse_u64(const std::string& text, uint64_t max, uint64_t& out) {
  if (text.empty() || text.size() > 20) return false;
  uint64_t v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    const uint64_t d = static_cast<uint64_t>(c - '0');
    if (d > max || v > (max - d) / 10) return false;  // d > max: max - d would wrap
    v = v * 10 + d;
  }
  out = v;
  return true;
}

uint64_t Fields::unsigned_or(const std::string& key, uint64_t fallback) {
  const std::optional<YAML::Node> node = lookup(key);
  if (!node) return fallback;
  uint64_t value = 0;
  if (!node->IsScalar() || !parse_u64(node->Scalar(), UINT64_MAX, value)) {
    error(key, "expected an integer in [0, 18446744073709551615]");
    return fallback;
  }
  return value;
}

long long Fields::get_integer(const std::string& key, long long min, long long max) {
  if (!has(key)) {
    known_.insert(key);
    error(key, "missing (an integer)");
    return min;
  }
  return integer_or(key, min, min, max);
}

bool Fields::bool_or(const std::string& key, bool fallback) {
  const std::optional<YAML::Node> node = lookup(key);
  if (!node) return fallback;
  bool value = false;
  if (!node->IsScalar() || !YAML::convert<bool>::decode(*node, value)) {
    error(key, "expected true or false");
    return fallback;
  }
  return value;
}

std::string Fields::string_or(const std::string& key, const std::string& fallback) {
  const std::optional<YAML::Node> node = lookup(key);
  if (!node) return fallback;
  if (!node->IsScalar()) {
    error(key, "expected a string");
    return fallback;
  }
  return node->Scalar();
}

std::string Fields::get_string(const std::string& key) {
  if (!has(key)) {
    known_.insert(key);
    error(key, "missing (a string)");
    return {};
  }
  return string_or(key, {});
}

std::string Fields::choice_or(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
  if (!has(key)) {
    known_.insert(key);
    return fallback;
  }
  std::string value = string_or(key, fallback);
  for (const auto& a : allowed)
    if (a == value) return value;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  error(key, "'" + value + "' is not one of: " + list);
  return fallback;
}

std::string Fields::get_choice(const std::string& key, const std::vector<std::string>& allowed) {
  if (!has(key)) {
    known_.insert(key);
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    error(key, "missing (one of: " + list + ")");
    return allowed.empty() ? std::string() : allowed.front();
  }
  return choice_or(key, allowed.front(), allowed);
}

std::vector<std::string> Fields::string_list(const std::string& key,
                                             const std::vector<std::string>& allowed) {
  std::vector<std::string> out;
  const std::optional<YAML::Node> node = lookup(key);
  if (!node) return out;
  if (!node->IsSequence()) {
    error(key, "expected a list such as [a, b]");
    return out;
  }
  for (size_t i = 0; i < node->size(); ++i) {
    const YAML::Node item = (*node)[i];
    const std::string value = item.IsScalar() ? item.Scalar() : std::string();
    bool valid = allowed.empty() && item.IsScalar();
    for (const auto& a : allowed) valid = valid || a == value;
    if (!valid) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      error(key, "item " + std::to_string(i) + " '" + value + "' is not one of: " + list);
      continue;
    }
    out.push_back(value);
  }
  return out;
}

std::optional<std::array<double, 3>> Fields::opt_vec3(const std::string& key, double min,
                                                      double max) {
  const std::optional<YAML::Node> node = lookup(key);
  if (!node) return std::nullopt;
  if (!node->IsSequence() || node->size() != 3) {
    error(key, "expected [x, y, z]");
    return std::nullopt;
  }
  // Every bad component is named (x, y or z), not only the first.
  std::array<double, 3> out{};
  bool ok = true;
  for (size_t i = 0; i < 3; ++i) {
    const YAML::Node item = (*node)[i];
    const std::string which = "component " + std::to_string(i) + " (" + "xyz"[i] + ")";
    double value = 0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, value)) {
      error(key, which + " is not a number");
      ok = false;
    } else if (!std::isfinite(value)) {
      error(key, which + " = " + item.Scalar() + " is not a finite number");
      ok = false;
    } else if (value < min || value > max) {
      error(key, which + " = " + item.Scalar() + " is outside " + range_text(min, max));
      ok = false;
    }
    out[i] = value;
  }
  if (!ok) return std::nullopt;
  return out;
}

std::array<double, 3> Fields::get_vec3(const std::string& key, double min, double max) {
  if (!has(key)) {
    known_.insert(key);
    error(key, "missing ([x, y, z])");
    return {};
  }
  return opt_vec3(key, min, max).value_or(std::array<double, 3>{});
}

std::optional<Fields> Fields::opt_map(const std::string& key) {
  const std::optional<YAML::Node> node = lookup(key);
  if (!node) return std::nullopt;
  if (!node->IsMap()) {
    error(key, "expected a mapping of key: value");
    return std::nullopt;
  }
  return Fields(*node, file_, field_path(key), *diag_);
}

std::vector<Fields> Fields::seq_of_maps(const std::string& key, size_t max_items) {
  std::vector<Fields> out;
  const std::optional<YAML::Node> node = lookup(key);
  if (!node) return out;
  if (!node->IsSequence()) {
    error(key, "expected a list");
    return out;
  }
  if (node->size() > max_items) {
    error(key, std::to_string(node->size()) + " items, more than the " + std::to_string(max_items) +
                   " a scenario may have here");
    return out;
  }
  const YAML::Node seq = *node;
  for (size_t i = 0; i < seq.size(); ++i) {
    out.emplace_back(seq[i], file_, field_path(key) + "[" + std::to_string(i) + "]", *diag_);
  }
  return out;
}

void Fields::finish() {
  if (!map_.IsMap()) return;
  for (auto it = map_.begin(); it != map_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (known_.count(key) == 0) {
      diag_->errors.push_back(file_ + ":" + line_of(it->first) + ": " + field_path(key) +
                              ": unknown field");
    }
  }
}

std::optional<YAML::Node> load_yaml_file(const std::string& path, Diagnostics& diag) {
  std::string text, error;
  if (!lgmd::yaml_input::read_file(path, kMaxScenarioFileBytes, text, error)) {
    diag.errors.push_back(path + ": " + error);
    return std::nullopt;
  }
  return parse_yaml_text(text, path, diag);
}

std::optional<YAML::Node> parse_yaml_text(const std::string& text, const std::string& path, Diagnostics& diag) {
  if (text.size() > kMaxScenarioFileBytes) {
    diag.errors.push_back(path + ": more than the " + std::to_string(kMaxScenarioFileBytes) +
                          " bytes this file may have");
    return std::nullopt;
  }
  const std::optional<YAML::Node> root =
      lgmd::yaml_input::parse(text, path, lgmd::yaml_input::kMaxDepth, diag.errors);
  if (!root) return std::nullopt;
  if (!root->IsMap()) {
    diag.errors.push_back(path + ":1: expected a mapping at the top level");
    return std::nullopt;
  }
  return root;
}

}  // namespace rig::scenario
