#include "rig/campaign/derived_scenario.hpp"

#include <filesystem>
#include <fstream>

#include "rig/scenario/load.hpp"

namespace rig::campaign {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  size_t from = 0;
  for (;;) {
    const size_t dot = key.find('.', from);
    parts.push_back(key.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
    if (dot == std::string::npos) return parts;
    from = dot + 1;
  }
}

bool is_index(const std::string& s) {
  return !s.empty() && s.size() < 7 && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

bool set_field(YAML::Node root, const std::string& key, const YAML::Node& value, std::string& error) {
  const auto parts = split_path(key);
  YAML::Node node = root;
  std::string walked;
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (node.IsSequence()) {
      if (!is_index(part) || std::stoul(part) >= node.size()) {
        error = "'" + walked + "' is a list of " + std::to_string(node.size()) +
                " items: '" + part + "' is not one of its indices";
        return false;
      }
      YAML::Node child = node[std::stoul(part)];
      if (last) {
        node[std::stoul(part)] = YAML::Clone(value);
        return true;
      }
      node.reset(child);
    } else {
      if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
        error = "'" + walked + "' is a value, not a mapping with a field '" + part + "'";
        return false;
      }
      if (last) {
        node[part] = YAML::Clone(value);
        return true;
      }
      YAML::Node child = node[part];
      if (!child.IsDefined() || child.IsNull()) {
        node[part] = YAML::Node(YAML::NodeType::Map);
        child = node[part];
      }
      node.reset(child);
    }
    walked += (walked.empty() ? "" : ".") + part;
  }
  return true;
}

bool write_trial_scenario(const Plan& plan, const TrialSpec& trial, const std::string& path,
                          const std::string& fixtures_dir, std::string& error) {
  const std::string& source = trial.scenario->file;
  YAML::Node root;
  try {
    root = YAML::LoadFile(source);
  } catch (const std::exception& e) {
    error = source + ": " + e.what();
    return false;
  }
  // A vehicle named by a relative path must still be found from the trial's folder.
  if (root["vehicle"] && root["vehicle"].IsScalar()) {
    const std::string v = root["vehicle"].Scalar();
    const bool is_path = v.find('/') != std::string::npos || v.find(".yaml") != std::string::npos;
    if (is_path && !fs::path(v).is_absolute())
      root["vehicle"] = fs::absolute(fs::path(source).parent_path() / v).lexically_normal().string();
  }
  std::string context;
  for (size_t k = 0; k < plan.matrix.size(); ++k) {
    const auto& axis = plan.matrix[k];
    const std::string here = plan.file + ":" + std::to_string(axis.line) + ": matrix." + axis.key;
    std::string why;
    if (!set_field(root, axis.key, axis.values[trial.level[k]], why)) {
      error = here + ": cannot be set in " + source + ": " + why;
      return false;
    }
    context += (context.empty() ? "" : ", ") + axis.key + " = " + axis.labels[trial.level[k]];
  }
  YAML::Emitter out;
  out << root;
  {
    std::ofstream f(path, std::ios::binary);
    f << "# " << trial.id << " of campaign " << plan.name << ": " << source
      << (context.empty() ? "" : " with " + context) << "\n"
      << out.c_str() << "\n";
    if (!f) {
      error = "cannot write " + path;
      return false;
    }
  }
  scenario::Diagnostics diag;
  if (!scenario::load_scenario(path, fixtures_dir, diag)) {
    error = trial.id + " (" + (context.empty() ? source : context) + ") is not a valid scenario:\n";
    for (const auto& e : diag.errors) error += "  " + e + "\n";
    for (const auto& axis : plan.matrix)
      error += "  (matrix key at " + plan.file + ":" + std::to_string(axis.line) + ": " + axis.key + ")\n";
    return false;
  }
  return true;
}

}  // namespace rig::campaign
