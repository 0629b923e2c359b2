#include "rig/world/vehicle_params_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

#include "lgmd/yaml/yaml_input.hpp"

namespace rig::world {
namespace {

using lgmd::yaml_input::shown;

// A key as the field of an error: itself when it looks like a name.
std::string field_name(const std::string& key) {
  const std::string s = shown(key);
  return s.front() == '\'' ? key : s;
}

constexpr size_t kMaxVehicleFileBytes = 64 * 1024;  // quad330.yaml is about 3 KB

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

// Collects problems for one file; every message is "file:line: field: ...".
class Reader {
 public:
  Reader(std::string file, std::vector<std::string>& problems) : file_(std::move(file)), problems_(problems) {}

  void problem(const YAML::Node& at, const std::string& field, const std::string& what) {
    std::ostringstream s;
    s << file_ << ":" << (at.Mark().is_null() ? 0 : at.Mark().line + 1) << ": " << field << ": " << what;
    problems_.push_back(s.str());
  }

  // The {value, unit, source} entry of `key`, or an invalid node after reporting why.
  YAML::Node entry(const YAML::Node& root, const std::string& key, const std::string& unit) {
    known_.insert(key);
    const YAML::Node e = root[key];
    if (!e) {
      problem(root, key, "missing (every vehicle parameter must be given with value, unit, source)");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    if (!e.IsMap()) {
      problem(e, key, "expected a mapping {value, unit, source}");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    for (const auto& kv : e) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(not a name)");
      if (k != "value" && k != "unit" && k != "source") problem(kv.first, key, "unknown key " + shown(k));
    }
    bool ok = true;
    if (!e["value"]) {
      problem(e, key + ".value", "missing");
      ok = false;
    }
    if (!e["unit"] || !e["unit"].IsScalar()) {
      problem(e, key + ".unit", "missing; expected '" + unit + "'");
      ok = false;
    } else if (e["unit"].as<std::string>() != unit) {
      problem(e["unit"], key + ".unit", "is " + shown(e["unit"].as<std::string>()) + ", expected '" + unit + "'");
      ok = false;
    }
    if (!e["source"] || !e["source"].IsScalar() || e["source"].as<std::string>().empty()) {
      problem(e, key + ".source", "missing; say where the value comes from (or that it is assumed, and why)");
    }
    return ok ? e["value"] : YAML::Node(YAML::NodeType::Undefined);
  }

  bool number(const YAML::Node& v, const std::string& field, double lo, double hi, double& out) {
    double x = 0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x)) {
      problem(v, field, "expected a number");
      return false;
    }
    if (x < lo || x > hi) {
      std::ostringstream s;
      s << x << " is outside [" << lo << ", " << hi << "]";
      problem(v, field, s.str());
      return false;
    }
    out = x;
    return true;
  }

  void scalar(const YAML::Node& root, const std::string& key, const std::string& unit, double lo, double hi,
              double& out) {
    const YAML::Node v = entry(root, key, unit);
    if (v.IsDefined()) number(v, key + ".value", lo, hi, out);
  }

  bool vec3_at(const YAML::Node& v, const std::string& field, double lo, double hi, Eigen::Vector3d& out) {
    if (!v.IsSequence() || v.size() != 3) {
      problem(v, field, "expected a list of 3 numbers [x, y, z]");
      return false;
    }
    Eigen::Vector3d r;
    bool ok = true;
    for (int i = 0; i < 3; ++i) ok = number(v[i], field + "[" + std::to_string(i) + "]", lo, hi, r[i]) && ok;
    if (ok) out = r;
    return ok;
  }

  void vec3(const YAML::Node& root, const std::string& key, const std::string& unit, double lo, double hi,
            Eigen::Vector3d& out) {
    const YAML::Node v = entry(root, key, unit);
    if (v.IsDefined()) vec3_at(v, key + ".value", lo, hi, out);
  }

  void rotors(const YAML::Node& root, std::array<RotorSpec, kRotorCount>& out) {
    const YAML::Node v = entry(root, "rotors", "m");
    if (!v.IsDefined()) return;
    if (!v.IsSequence() || v.size() != kRotorCount) {
      problem(v, "rotors.value", "expected a list of " + std::to_string(kRotorCount) + " rotors {position_m, spin}");
      return;
    }
    for (int i = 0; i < kRotorCount; ++i) {
      const std::string field = "rotors.value[" + std::to_string(i) + "]";
      const YAML::Node r = v[i];
      if (!r.IsMap()) {
        problem(r, field, "expected a mapping {position_m, spin}");
        continue;
      }
      for (const auto& kv : r) {
        const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(not a name)");
        if (k != "position_m" && k != "spin") problem(kv.first, field, "unknown key " + shown(k));
      }
      if (!r["position_m"]) {
        problem(r, field + ".position_m", "missing");
      } else {
        vec3_at(r["position_m"], field + ".position_m", -2.0, 2.0, out[i].position_m);
      }
      const std::string spin = r["spin"] && r["spin"].IsScalar() ? r["spin"].as<std::string>() : "";
      if (spin == "ccw") {
        out[i].spin = RotorSpin::ccw;
      } else if (spin == "cw") {
        out[i].spin = RotorSpin::cw;
      } else {
        problem(r["spin"] ? r["spin"] : r, field + ".spin", "expected 'ccw' or 'cw' (seen from above)");
      }
    }
  }

  void unknown_keys(const YAML::Node& root) {
    for (const auto& kv : root) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(not a name)");
      if (!known_.count(k)) problem(kv.first, field_name(k), "unknown vehicle parameter");
    }
  }

 private:
  std::string file_;
  std::vector<std::string>& problems_;
  std::set<std::string> known_;
};

}  // namespace

VehicleFileError::VehicleFileError(const std::vector<std::string>& problems)
    : std::runtime_error(join_lines(problems)), problems_(problems) {}

VehicleParams load_vehicle_params(const std::string& path) {
  // A scenario names this file: it may be any file, so it is bounded before
  // it is read, and no error quotes a line of it (only names).
  std::string text, error;
  if (!lgmd::yaml_input::read_file(path, kMaxVehicleFileBytes, text, error))
    throw VehicleFileError({path + ":0: " + error + " (the vehicle file)"});
  return load_vehicle_params_text(text, path);
}

VehicleParams load_vehicle_params_text(const std::string& text, const std::string& path) {
  std::vector<std::string> problems;
  if (text.size() > kMaxVehicleFileBytes)
    throw VehicleFileError({path + ":0: more than the " + std::to_string(kMaxVehicleFileBytes) +
                            " bytes a vehicle file may have"});
  const std::optional<YAML::Node> parsed = lgmd::yaml_input::parse(text, path, lgmd::yaml_input::kMaxDepth, problems);
  if (!parsed) throw VehicleFileError(problems);
  const YAML::Node& root = *parsed;
  if (!root.IsMap()) throw VehicleFileError({path + ":1: expected a mapping of vehicle parameters"});

  Reader r(path, problems);
  VehicleParams p;
  r.scalar(root, "mass_kg", "kg", 0.01, 20.0, p.mass_kg);
  r.vec3(root, "inertia_kg_m2", "kg m^2", 1e-6, 10.0, p.inertia_kg_m2);
  r.vec3(root, "hull_size_m", "m", 0.01, 3.0, p.hull_size_m);
  r.rotors(root, p.rotors);
  r.scalar(root, "thrust_coefficient_n_per_rad2_s2", "N s^2/rad^2", 1e-9, 1e-2, p.thrust_coefficient_n_per_rad2_s2);
  r.scalar(root, "torque_coefficient_nm_per_rad2_s2", "N m s^2/rad^2", 0.0, 1e-3,
           p.torque_coefficient_nm_per_rad2_s2);
  r.scalar(root, "max_rotor_speed_rad_s", "rad/s", 1.0, 1e4, p.max_rotor_speed_rad_s);
  r.scalar(root, "motor_time_constant_s", "s", 0.0, 1.0, p.motor_time_constant_s);
  r.vec3(root, "linear_drag_n_s_per_m", "N s/m", 0.0, 100.0, p.linear_drag_n_s_per_m);
  r.vec3(root, "quadratic_drag_n_s2_per_m2", "N s^2/m^2", 0.0, 100.0, p.quadratic_drag_n_s2_per_m2);
  r.vec3(root, "rotational_drag_nm_s_per_rad", "N m s/rad", 0.0, 10.0, p.rotational_drag_nm_s_per_rad);
  r.scalar(root, "friction", "1", 0.0, 2.0, p.friction);
  r.scalar(root, "restitution", "1", 0.0, 1.0, p.restitution);
  r.unknown_keys(root);
  if (!problems.empty()) throw VehicleFileError(problems);
  return p;
}

}  // namespace rig::world
