#include "lgmd/yaml/params_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "lgmd/yaml/yaml_input.hpp"

namespace lgmd {

namespace {

constexpr size_t kMaxParamsFileBytes = 64 * 1024;  // a parameter file is a few hundred bytes

std::string where(const std::string& source, const YAML::Mark& mark) {
  std::ostringstream os;
  os << source << ":" << (mark.line >= 0 ? mark.line + 1 : 0);
  return os.str();
}

bool parse_float(const std::string& text, double& out) {
  if (text.empty()) return false;
  std::istringstream is(text);
  is.imbue(std::locale::classic());
  is >> out;
  return !is.fail() && is.eof() && std::isfinite(out);
}

template <typename Enum>
bool parse_enum(const std::string& text, Enum& out, std::string& names, uint8_t count) {
  names.clear();
  for (uint8_t i = 0; i < count; ++i) {
    const auto e = static_cast<Enum>(i);
    names += (i ? ", " : "");
    names += to_string(e);
    if (text == to_string(e)) {
      out = e;
      return true;
    }
  }
  return false;
}

}  // namespace

bool set_param(const std::string& key, const std::string& value, Params& params, std::string& error) {
  // Errors quote a key or value only when it looks like one (a file that is
  // not a parameter file is never echoed).
  const std::string prefix = "key " + yaml_input::shown(key) + ": ";
  Params out = params;
  bool known = false;
  for (const FloatParamSpec& spec : kFloatParams) {
    if (key != spec.name) continue;
    known = true;
    double v = 0.0;
    if (!parse_float(value, v)) {
      error = prefix + yaml_input::shown(value) + " is not a finite number";
      return false;
    }
    if (v < static_cast<double>(spec.min) || v > static_cast<double>(spec.max)) {
      std::ostringstream os;
      os << prefix << value << " out of range [" << spec.min << ", " << spec.max << "] ("
         << spec.unit << ")";
      error = os.str();
      return false;
    }
    out.*spec.member = static_cast<float>(v);
  }
  for (const IntParamSpec& spec : kIntParams) {
    if (key != spec.name) continue;
    known = true;
    double v = 0.0;
    if (!parse_float(value, v) || v != std::floor(v)) {
      error = prefix + yaml_input::shown(value) + " is not an integer";
      return false;
    }
    if (v < spec.min || v > spec.max) {
      std::ostringstream os;
      os << prefix << value << " out of range [" << int{spec.min} << ", " << int{spec.max}
         << "] (" << spec.unit << ")";
      error = os.str();
      return false;
    }
    out.*spec.member = static_cast<uint8_t>(v);
  }
  std::string names;
  bool enum_ok = true;
  if (key == "normalisation") {
    known = true;
    enum_ok = parse_enum(value, out.normalisation, names, 2);
  } else if (key == "selectivity") {
    known = true;
    enum_ok = parse_enum(value, out.selectivity, names, kSelectivityCount);
  } else if (key == "escape_policy") {
    known = true;
    enum_ok = parse_enum(value, out.escape_policy, names, kEscapePolicyCount);
  }
  if (!enum_ok) {
    error = prefix + yaml_input::shown(value) + " is not one of " + names;
    return false;
  }
  if (!known) {
    error = prefix + "unknown parameter";
    return false;
  }
  params = out;
  return true;
}

bool parse_params_yaml(const std::string& text, const std::string& source_name,
                       Params& params, std::string& error) {
  std::vector<std::string> problems;
  const std::optional<YAML::Node> parsed = yaml_input::parse(text, source_name, yaml_input::kMaxDepth, problems);
  if (!parsed) {
    error = problems.front();
    return false;
  }
  const YAML::Node& root = *parsed;
  if (root.IsNull()) return true;  // an empty file changes nothing
  if (!root.IsMap()) {
    error = where(source_name, root.Mark()) + ": expected a map of parameter: value";
    return false;
  }
  Params out = params;
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string loc = where(source_name, kv.first.Mark());
    if (!kv.first.IsScalar()) {
      error = loc + ": keys must be parameter names";
      return false;
    }
    const std::string key = kv.first.Scalar();
    const std::string prefix = loc + ": key " + yaml_input::shown(key) + ": ";
    if (!seen.insert(key).second) {
      error = prefix + "given twice";
      return false;
    }
    if (!kv.second.IsScalar()) {
      error = prefix + "expected a scalar value";
      return false;
    }
    const std::string value = kv.second.Scalar();
    if (!set_param(key, value, out, error)) {
      error = loc + ": " + error;
      return false;
    }
  }
  if (const char* bad = check_params(out)) {
    error = source_name + ": " + bad;
    return false;
  }
  params = out;
  return true;
}

bool load_params_yaml(const std::string& path, Params& params, std::string& error) {
  std::string text;
  if (!yaml_input::read_file(path, kMaxParamsFileBytes, text, error)) {
    error = path + ": " + error;
    return false;
  }
  return parse_params_yaml(text, path, params, error);
}

std::string params_to_yaml(const Params& params) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(9);
  os << "# lgmd::Params (lgmd/include/lgmd/params.hpp)\n";
  for (const FloatParamSpec& spec : kFloatParams) {
    os << spec.name << ": " << params.*spec.member << "  # " << spec.unit << "\n";
  }
  for (const IntParamSpec& spec : kIntParams) {
    os << spec.name << ": " << int{params.*spec.member} << "  # " << spec.unit << "\n";
  }
  os << "normalisation: " << to_string(params.normalisation) << "\n";
  os << "selectivity: " << to_string(params.selectivity) << "\n";
  os << "escape_policy: " << to_string(params.escape_policy) << "\n";
  return os.str();
}

}  // namespace lgmd
