#include "rig/campaign/plan.hpp"

#include "rig/scenario/load.hpp"

#include <cstdio>
#include <tuple>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace rig::campaign {
namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxTrials = 100000;  // a typo (seeds: {count: 1e9}), not a campaign

std::string line_of(const YAML::Node& n) {
  return n.Mark().is_null() ? "?" : std::to_string(n.Mark().line + 1);
}

std::string value_label(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << v;
  return e.c_str();
}

// FNV-1a, 64 bit: a digest of the plan's meaning, not a security measure.
void mix(uint64_t& h, const std::string& s) {
  for (const unsigned char c : s) {
    h ^= c;
    h *= 0x100000001B3ull;
  }
  h ^= 0xFF;  // field separator
  h *= 0x100000001B3ull;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string digest_of(const Plan& p) {
  uint64_t h = 0xCBF29CE484222325ull;
  mix(h, p.name);
  for (const auto& s : p.scenarios) {
    mix(h, s.name);
    mix(h, file_text(s.file));
  }
  for (const auto seed : p.seeds) mix(h, std::to_string(seed));
  for (const auto& a : p.matrix) {
    mix(h, a.key);
    for (const auto& l : a.labels) mix(h, l);
  }
  mix(h, p.duration_s ? std::to_string(*p.duration_s) : "-");
  mix(h, std::to_string(p.save_camera_every));
  // Only a plan that flies a board image mixes more, so the digests of
  // host-only plans (and the shards already run with them) stay as they were.
  if (p.firmware.fc_board) mix(h, "fc=board:" + file_text(p.firmware.fc_image));
  if (p.firmware.detector_board) mix(h, "detector=board:" + file_text(p.firmware.detector_image));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

bool parse_seed(const YAML::Node& n, uint64_t& out) {
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) || v < 0) return false;
  out = static_cast<uint64_t>(v);
  return true;
}

std::vector<uint64_t> read_seeds(const YAML::Node& root, const std::string& file,
                                 scenario::Diagnostics& diag) {
  std::vector<uint64_t> seeds;
  const YAML::Node n = root["seeds"];
  if (!n.IsDefined() || n.IsNull()) return {1};
  const std::string where = file + ":" + line_of(n) + ": seeds";
  if (n.IsSequence()) {
    std::set<uint64_t> seen;
    for (size_t i = 0; i < n.size(); ++i) {
      uint64_t s = 0;
      if (!parse_seed(n[i], s)) {
        diag.errors.push_back(file + ":" + line_of(n[i]) + ": seeds[" + std::to_string(i) +
                              "]: expected a non-negative integer");
        continue;
      }
      if (!seen.insert(s).second) {
        diag.errors.push_back(file + ":" + line_of(n[i]) + ": seeds[" + std::to_string(i) +
                              "]: seed " + std::to_string(s) + " is listed twice");
        continue;
      }
      seeds.push_back(s);
    }
    if (n.size() == 0) diag.errors.push_back(where + ": the list is empty");
    return seeds;
  }
  if (n.IsMap()) {
    scenario::Fields f(n, file, "seeds", diag);
    const auto first = static_cast<uint64_t>(
        f.integer_or("first", 1, 0, std::numeric_limits<int64_t>::max() - static_cast<long long>(kMaxTrials)));
    const auto count = static_cast<uint64_t>(f.get_integer("count", 1, static_cast<long long>(kMaxTrials)));
    f.finish();
    for (uint64_t k = 0; k < count; ++k) seeds.push_back(first + k);
    return seeds;
  }
  diag.errors.push_back(where + ": expected a list of seeds or {first: N, count: M}");
  return seeds;
}

// firmware: {fc: host|board, detector: host|board, fc_image: PATH, detector_image: PATH}
PlanFirmware read_firmware(scenario::Fields& top) {
  PlanFirmware fw;
  auto f = top.opt_map("firmware");
  if (!f) return fw;
  fw.fc_board = f->choice_or("fc", "host", {"host", "board"}) == "board";
  fw.detector_board = f->choice_or("detector", "host", {"host", "board"}) == "board";
  for (const auto& [key, on, fallback, out] :
       {std::tuple{"fc_image", fw.fc_board, "build-arm/bin/fc-firmware.elf", &fw.fc_image},
        std::tuple{"detector_image", fw.detector_board, "build-arm/bin/lgmd-detector.elf", &fw.detector_image}}) {
    const bool given = f->has(key);
    const std::string path = f->string_or(key, fallback);
    if (given && !on) {
      f->error(key, std::string("names an image, but ") + (std::string(key) == "fc_image" ? "fc" : "detector") +
                        " is not board");
      continue;
    }
    if (!on) continue;
    std::error_code ec;
    const fs::path abs = fs::absolute(path, ec);
    if (ec || !fs::is_regular_file(abs, ec)) {
      f->error(key, path + ": no such file (relative to the working folder " + fs::current_path(ec).string() +
                        "; scripts/board-size.sh builds the images)");
      continue;
    }
    *out = abs.lexically_normal().string();
  }
  f->finish();
  return fw;
}

}  // namespace

std::vector<std::string> PlanFirmware::trial_args() const {
  if (!any_board()) return {};
  std::vector<std::string> a{"--firmware", std::string("fc=") + (fc_board ? "board" : "host") +
                                               ",detector=" + (detector_board ? "board" : "host")};
  if (fc_board) a.insert(a.end(), {"--board-image", "fc=" + fc_image});
  if (detector_board) a.insert(a.end(), {"--board-image", "detector=" + detector_image});
  // Trials at once fill the cores already: a second thread per trial would
  // only add hand-overs (a sweep's --board-threads comes after and wins).
  if (fc_board && detector_board) a.insert(a.end(), {"--board-threads", "1"});
  return a;
}

std::string resolve_scenario(const std::string& name, const std::string& base_dir,
                             const std::string& fixtures_dir) {
  const fs::path as_path = fs::path(name).is_absolute() ? fs::path(name) : fs::path(base_dir) / name;
  if (fs::is_regular_file(as_path)) return as_path.lexically_normal().string();
  if (fs::is_regular_file(name)) return name;
  const fs::path named = fs::path(fixtures_dir) / "scenarios" / (name + ".yaml");
  if (name.find('/') == std::string::npos && fs::exists(named)) return named.string();
  return name;  // the scenario loader reports it missing, as the user wrote it
}

std::optional<Plan> load_plan(const std::string& path, const std::string& fixtures_dir,
                              scenario::Diagnostics& diag) {
  const auto root = scenario::load_yaml_file(path, diag);
  if (!root) return std::nullopt;
  scenario::Fields top(*root, path, "", diag);
  // seeds (a list or a mapping) and matrix (keys that are field paths) are
  // read by hand below; these calls only mark them as known fields.
  const YAML::Node seeds_node = (*root)["seeds"];
  if (seeds_node.IsDefined() && seeds_node.IsMap())
    top.opt_map("seeds");
  else if (seeds_node.IsDefined())
    top.string_list("seeds", {});
  Plan p;
  p.file = path;
  p.name = top.get_string("name");
  p.description = top.string_or("description", "");
  const std::string base_dir = fs::path(path).parent_path().string();
  for (const auto& s : top.string_list("scenarios", {}))
    p.scenarios.push_back({s, resolve_scenario(s, base_dir, fixtures_dir)});
  if (!top.has("scenarios")) top.error("scenarios", "missing (a list of scenario names or files)");
  else if (p.scenarios.empty() && diag.ok()) top.error("scenarios", "the list is empty");
  p.seeds = read_seeds(*root, path, diag);
  p.duration_s = top.opt_number("duration_s", 0.01, 3600.0);
  p.save_camera_every = static_cast<uint32_t>(top.integer_or("save_camera_every", 0, 0, 1000000));
  p.firmware = read_firmware(top);

  const YAML::Node matrix = (*root)["matrix"];
  if (matrix.IsDefined() && !matrix.IsNull()) {
    top.opt_map("matrix");  // reports a matrix that is not a mapping
    if (matrix.IsMap()) {
      for (auto it = matrix.begin(); it != matrix.end(); ++it) {
        MatrixAxis axis;
        axis.key = it->first.Scalar();
        axis.line = it->first.Mark().is_null() ? 0 : it->first.Mark().line + 1;
        const std::string where = path + ":" + std::to_string(axis.line) + ": matrix." + axis.key;
        bool bad_key = axis.key.empty() || axis.key.front() == '.' || axis.key.back() == '.' ||
                       axis.key.find("..") != std::string::npos;
        if (bad_key) diag.errors.push_back(where + ": expected a field path such as links.radio.faults.byte_drop_rate");
        for (const auto& a : p.matrix)
          if (a.key == axis.key) diag.errors.push_back(where + ": listed twice");
        if (axis.key == "name" || axis.key == "seed")
          diag.errors.push_back(where + ": not a matrix key (seeds go in seeds:, and the name stays the scenario's)");
        if (!it->second.IsSequence() || it->second.size() == 0) {
          diag.errors.push_back(where + ": expected a non-empty list of values");
          continue;
        }
        std::set<std::string> seen;
        for (size_t i = 0; i < it->second.size(); ++i) {
          const YAML::Node v = it->second[i];
          const std::string label = value_label(v);
          if (!seen.insert(label).second)
            diag.errors.push_back(path + ":" + line_of(v) + ": matrix." + axis.key + "[" +
                                  std::to_string(i) + "]: value " + label + " is listed twice");
          axis.values.push_back(v);
          axis.labels.push_back(label);
        }
        p.matrix.push_back(std::move(axis));
      }
    }
  }
  top.finish();

  size_t trials = p.scenarios.size() * p.seeds.size();
  for (const auto& a : p.matrix) trials *= std::max<size_t>(1, a.values.size());
  if (trials > kMaxTrials)
    diag.errors.push_back(path + ": the plan makes " + std::to_string(trials) + " trials (at most " +
                          std::to_string(kMaxTrials) + ")");

  // Every scenario must load on its own (the matrix values are checked per
  // trial when its scenario is written: derived_scenario.hpp).
  for (const auto& s : p.scenarios) {
    scenario::Diagnostics sd;
    if (!scenario::load_scenario(s.file, fixtures_dir, sd))
      for (const auto& e : sd.errors) diag.errors.push_back(e + " (scenario of plan " + path + ")");
  }
  if (!diag.ok()) return std::nullopt;

  p.digest = digest_of(p);
  return p;
}

std::vector<TrialSpec> expand(const Plan& plan) {
  std::vector<TrialSpec> out;
  size_t combos = 1;
  for (const auto& a : plan.matrix) combos *= a.values.size();
  for (const auto& s : plan.scenarios) {
    for (size_t c = 0; c < combos; ++c) {
      std::vector<size_t> level(plan.matrix.size());
      size_t rest = c;
      for (size_t k = plan.matrix.size(); k-- > 0;) {  // the last key changes fastest
        level[k] = rest % plan.matrix[k].values.size();
        rest /= plan.matrix[k].values.size();
      }
      for (const auto seed : plan.seeds) {
        TrialSpec t;
        t.index = out.size();
        t.scenario = &s;
        t.seed = seed;
        t.level = level;
        char id[64];
        std::snprintf(id, sizeof id, "t%04zu", t.index);
        t.id = std::string(id) + "-" + fs::path(s.name).stem().string() +
               (plan.matrix.empty() ? "" : "-c" + std::to_string(c)) + "-s" + std::to_string(seed);
        out.push_back(std::move(t));
      }
    }
  }
  return out;
}

Plan sweep_plan(const std::vector<PlanScenario>& scenarios, uint64_t seeds) {
  Plan p;
  p.file = "(command line)";
  p.name = "sweep";
  p.scenarios = scenarios;
  for (uint64_t s = 1; s <= seeds; ++s) p.seeds.push_back(s);
  p.digest = digest_of(p);
  return p;
}

bool in_shard(const TrialSpec& t, uint32_t shard_index, uint32_t shard_count) {
  return shard_count <= 1 || t.index % shard_count == shard_index - 1;
}

}  // namespace rig::campaign
