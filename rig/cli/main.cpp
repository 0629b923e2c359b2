// lgmd-rig: the command line of the rig.
//
//   lgmd-rig list [--fixtures DIR]           scenarios shipped in fixtures/scenarios
//   lgmd-rig check SCENARIO...               validate scenario files, report every error
//   lgmd-rig --help
//
// Exit status: 0 success; 1 a check failed; 2 bad command line.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "scenario/load.hpp"

#ifndef RIG_DEFAULT_FIXTURES_DIR
#error "RIG_DEFAULT_FIXTURES_DIR must name the fixtures folder"
#endif

namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "usage: lgmd-rig <command> [options]\n"
    "\n"
    "commands:\n"
    "  list                     list the scenarios in the fixtures folder\n"
    "  check SCENARIO...        check scenario files against the schema\n"
    "\n"
    "options:\n"
    "  --fixtures DIR           fixtures folder (default: " RIG_DEFAULT_FIXTURES_DIR ")\n"
    "  -h, --help               this text\n"
    "\n"
    "A scenario is a YAML file (docs/scenarios.md); a bare name such as\n"
    "'hover-push-left' means fixtures/scenarios/hover-push-left.yaml.\n";

struct Options {
  std::string command;
  std::vector<std::string> args;
  std::string fixtures = RIG_DEFAULT_FIXTURES_DIR;
};

bool parse(int argc, char** argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      o.command = "help";
      return true;
    }
    if (a == "--fixtures") {
      if (i + 1 >= argc) {
        error = "--fixtures needs a folder";
        return false;
      }
      o.fixtures = argv[++i];
    } else if (a.rfind("--", 0) == 0) {
      error = "unknown option '" + a + "'";
      return false;
    } else if (o.command.empty()) {
      o.command = a;
    } else {
      o.args.push_back(a);
    }
  }
  if (o.command.empty()) {
    error = "no command given";
    return false;
  }
  return true;
}

std::string resolve_scenario(const std::string& name, const std::string& fixtures) {
  if (fs::exists(name)) return name;
  const fs::path named = fs::path(fixtures) / "scenarios" / (name + ".yaml");
  if (name.find('/') == std::string::npos && fs::exists(named)) return named.string();
  return name;  // the loader reports it as missing, with the path the user gave
}

int list_scenarios(const Options& o) {
  const fs::path dir = fs::path(o.fixtures) / "scenarios";
  if (!fs::is_directory(dir)) {
    std::fprintf(stderr, "lgmd-rig: no scenarios folder at %s\n", dir.c_str());
    return 1;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  int bad = 0;
  for (const auto& f : files) {
    rig::scenario::Diagnostics diag;
    const auto s = rig::scenario::load_scenario(f.string(), o.fixtures, diag);
    if (!s) {
      std::fprintf(stderr, "%s", diag.joined().c_str());
      ++bad;
      continue;
    }
    std::printf("%-28s %6.1f s  %s\n", f.stem().c_str(), s->duration_s, s->description.c_str());
  }
  return bad == 0 ? 0 : 1;
}

int check_scenarios(const Options& o) {
  if (o.args.empty()) {
    std::fprintf(stderr, "lgmd-rig check: name at least one scenario\n");
    return 2;
  }
  int bad = 0;
  for (const auto& a : o.args) {
    rig::scenario::Diagnostics diag;
    const std::string path = resolve_scenario(a, o.fixtures);
    if (rig::scenario::load_scenario(path, o.fixtures, diag)) {
      std::printf("%s: ok\n", path.c_str());
    } else {
      std::fprintf(stderr, "%s", diag.joined().c_str());
      ++bad;
    }
  }
  return bad == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string error;
  if (!parse(argc, argv, o, error)) {
    std::fprintf(stderr, "lgmd-rig: %s\n\n%s", error.c_str(), kUsage);
    return 2;
  }
  if (o.command == "help") {
    std::printf("%s", kUsage);
    return 0;
  }
  if (o.command == "list") return list_scenarios(o);
  if (o.command == "check") return check_scenarios(o);
  std::fprintf(stderr, "lgmd-rig: unknown command '%s'\n\n%s", o.command.c_str(), kUsage);
  return 2;
}
