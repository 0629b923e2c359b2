// lgmd-rig: the command line of the rig.
//
//   lgmd-rig list [--fixtures DIR]           scenarios shipped in fixtures/scenarios
//   lgmd-rig check SCENARIO...               validate scenario files, report every error
//   lgmd-rig run [SCENARIO] [--seed N] [--out DIR]   one whole-system trial
//   lgmd-rig sweep SCENARIO... --seeds N [--min-pass K] [--max-collisions K] [-j N]  N seeds of each
//   lgmd-rig campaign PLAN.yaml --out DIR [-j N] [--shard I/N]   a fault campaign (rig/campaign)
//   lgmd-rig monitor|probe|replay-link ...   board bring-up (rig/bringup, docs/boards.md)
//   lgmd-rig --help
//
// Exit status: 0 success (run: the trial passed); 1 a check or the trial
// failed, or the trial could not start; 2 bad command line.
#include <algorithm>
#include <optional>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "rig/bringup/commands.hpp"
#include "rig/campaign/campaign_cli.hpp"
#include "rig/campaign/plan.hpp"
#include "rig/process/child_guard.hpp"
#include "rig/scenario/load.hpp"
#include "rig/scenario/yaml_fields.hpp"
#include "rig/trial/trial_runner.hpp"
#include "rig/world/vehicle_params_file.hpp"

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
    "  run [SCENARIO]           run one whole-system trial (default: " RIG_DEFAULT_SCENARIO ")\n"
    "  sweep SCENARIO...        run seeds 1..N of each scenario; exit 0 when at least\n"
    "                           --min-pass K of all the trials passed (default: all) and\n"
    "                           at most --max-collisions of them collided\n"
    "\n"
    "options:\n"
    "  --fixtures DIR           fixtures folder (default: " RIG_DEFAULT_FIXTURES_DIR ")\n"
    "  --seed N                 run: override the scenario's seed\n"
    "  --out DIR                run/sweep: output folder (default: out/SCENARIO; sweep: out/sweep)\n"
    "  --firmware-dir DIR       run/sweep: where fc-firmware and lgmd-detector are\n"
    "                           (default: beside lgmd-rig)\n"
    "  --firmware KIND          run/sweep: host (default) or board for both firmwares, or per\n"
    "                           firmware: fc=board,detector=host (board: the .elf in the\n"
    "                           STM32F407 emulator)\n"
    "  --board-image WHO=PATH   run/sweep: a board image, fc=PATH or detector=PATH (default\n"
    "                           build-arm/bin/fc-firmware.elf, build-arm/bin/lgmd-detector.elf)\n"
    "  --board-threads N        run/sweep: with both board images, 2 (run's default) runs the\n"
    "                           FC's in a thread of its own, beside the detector's; 1 (sweep's\n"
    "                           default: its trials fill the cores) keeps all board emulation\n"
    "                           in the rig's thread (the same logs)\n"
    "  --quantum-us N           run/sweep: lockstep quantum, a multiple of the 1 ms physics step\n"
    "                           (default 2000: one FC control cycle)\n"
    "  --duration-s S           run/sweep: stop after S simulated seconds (default: the scenario's)\n"
    "  --save-camera-every N    run/sweep: save every N-th camera frame as PNG (default 30; 0 none)\n"
    "  --mavlink-udp PORT       run: send the ground station's telemetry live as MAVLink v2\n"
    "                           datagrams to 127.0.0.1:PORT (QGroundControl, MAVProxy: 14550);\n"
    "                           sends never wait, refused ones are counted (default: off)\n"
    "  --tap LINK=PATH          run: a read-only PTY at PATH (a symlink) with a copy of the\n"
    "                           bytes LINK delivers (detector_fc: what the FC receives;\n"
    "                           fc_detector: what the detector receives; radio: the\n"
    "                           telemetry frames the ground station receives); a\n"
    "                           reader that stops never stalls the trial (drops counted)\n"
    "  --realtime               run: a wall-clock trial: the world steps at wall-clock pace,\n"
    "                           both firmwares run free on their own clocks; not\n"
    "                           deterministic (docs/realtime.md)\n"
    "  --max-behind-ms MS       run --realtime: a world step starting more than MS after its\n"
    "                           time on the wall clock fails the trial as fallen behind\n"
    "                           (default 100)\n"
    "  --realtime-step-load-us US  run --realtime: burn US of wall time in every world step\n"
    "                           (a slowed world, for checking the bound; default 0)\n"
    "  --board detector=DEV     run --realtime: the detector is a real board on the serial\n"
    "                           device DEV (raw, the link's baud, 8N1), not a host process;\n"
    "                           a hang-up ends the trial, named (docs/realtime.md)\n"
    "  --board fc=DEV,console=DEV2[,can=IFACE]\n"
    "                           run --realtime: the FC is a real board running the HIL\n"
    "                           image: its detector link on DEV, its console on DEV2, its\n"
    "                           sensor bus on the SocketCAN interface IFACE (default can0);\n"
    "                           bus-off or a hang-up ends the trial, named (docs/boards.md)\n"
    "  --seeds N                sweep: seeds 1..N (default 10)\n"
    "  --min-pass K             sweep: trials that must pass (default: all of them)\n"
    "  --max-collisions K       sweep: and at most K of them may collide (default: any number)\n"
    "  -j N                     sweep: trials at once (default: one per CPU)\n"
    "  -h, --help               this text\n"
    "\n"
    "A scenario is a YAML file (docs/scenarios.md); a bare name such as\n"
    "'hover-push-left' means fixtures/scenarios/hover-push-left.yaml.\n";

// An option's line of kUsage names the commands that take it in the first
// word of its description, before a colon: "run:", "run/sweep:",
// "run --realtime:".
bool names(const std::string& option_line, const std::string& command) {
  const size_t gap = option_line.find("  ", 2);  // after the option and its value
  const size_t start = gap == std::string::npos ? gap : option_line.find_first_not_of(' ', gap);
  if (start == std::string::npos) return false;
  const size_t colon = option_line.find(':', start);
  if (colon == std::string::npos) return false;
  const size_t space = option_line.find(' ', start);
  // "run:", "run/sweep:", or "run --realtime:"; not a sentence with a colon.
  if (space < colon && option_line.compare(space, 3, " --") != 0) return false;
  const std::string label = option_line.substr(start, std::min(space, colon) - start);
  for (size_t at = 0; at <= label.size();) {
    const size_t slash = std::min(label.find('/', at), label.size());
    if (label.compare(at, slash - at, command) == 0 && slash - at == command.size()) return true;
    at = slash + 1;
  }
  return false;
}

// The help of one command: its usage line and the options it takes (the
// lines of kUsage that name it), or all of kUsage.
std::string usage_of(const std::string& command) {
  if (command != "list" && command != "check" && command != "run" && command != "sweep") return kUsage;
  std::string out, line, options;
  std::string text = kUsage;
  size_t at = 0;
  bool in_command = false, in_option = false;
  while (at < text.size()) {
    const size_t nl = text.find('\n', at);
    line = text.substr(at, nl - at);
    at = nl == std::string::npos ? text.size() : nl + 1;
    const bool continuation = line.rfind("                           ", 0) == 0;
    if (line.rfind("  " + command + " ", 0) == 0 || line == "  " + command) {
      in_command = true;
      out += "usage: lgmd-rig " + line.substr(2) + "\n";
      continue;
    }
    if (continuation) {
      if (in_command) out += line + "\n";
      if (in_option) options += line + "\n";
      continue;
    }
    in_command = false;
    in_option = line.rfind("  -", 0) == 0 && (line.find("--fixtures") != std::string::npos || names(line, command));
    if (in_option) options += line + "\n";
  }
  out += "\noptions:\n" + options + "  -h, --help               this text\n";
  return out;
}

struct Options {
  std::string command;
  std::string help_for;  // the command before --help, if any
  std::vector<std::string> args;
  std::string fixtures = RIG_DEFAULT_FIXTURES_DIR;
  std::optional<uint64_t> seed;
  std::string out_dir;
  std::string firmware_dir;
  uint32_t quantum_us = 2000;
  std::optional<double> duration_s;
  uint32_t save_camera_every = 30;
  std::optional<uint16_t> mavlink_udp_port;
  std::vector<std::pair<std::string, std::string>> taps;  // --tap LINK=PATH
  uint64_t seeds = 10;
  std::optional<uint64_t> min_pass;
  std::optional<uint64_t> max_collisions;
  bool fc_board = false;
  std::string fc_board_image = "build-arm/bin/fc-firmware.elf";
  bool detector_board = false;
  std::optional<unsigned> board_threads;  // --board-threads; run's default 2
  std::string detector_board_image = "build-arm/bin/lgmd-detector.elf";
  unsigned jobs = 0;  // sweep: 0 is the runner's default
  bool realtime = false;
  std::optional<uint32_t> max_behind_ms;
  std::optional<uint32_t> realtime_step_load_us;
  std::string detector_device;  // --board detector=DEV
  std::optional<rig::endpoint::FcDeviceWiring> fc_device;  // --board fc=DEV,console=DEV2,can=IFACE
  bool any_board() const { return !detector_device.empty() || fc_device.has_value(); }
};

// --board detector=DEV | fc=DEV,console=DEV2[,can=IFACE]
bool parse_board(const std::string& v, Options& o, std::string& error) {
  auto fail = [&](const std::string& why) {
    error = "--board '" + v + "': " + why;
    return false;
  };
  if (v.rfind("detector=", 0) == 0) {
    if (v.size() == 9) return fail("expected detector=DEV");
    if (!o.detector_device.empty()) return fail("the detector's device is given twice");
    o.detector_device = v.substr(9);
    return true;
  }
  if (v.rfind("fc=", 0) != 0) return fail("expected detector=DEV or fc=DEV,console=DEV2[,can=IFACE]");
  if (o.fc_device) return fail("the FC's devices are given twice");
  rig::endpoint::FcDeviceWiring w;
  size_t start = 0;
  bool first = true;
  while (start <= v.size()) {
    const size_t comma = std::min(v.find(',', start), v.size());
    const std::string item = v.substr(start, comma - start);
    start = comma + 1;
    const size_t eq = item.find('=');
    const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (eq == std::string::npos || value.empty()) return fail("'" + item + "' is not KEY=VALUE");
    if (first != (key == "fc")) return fail(first ? "fc=DEV comes first" : "fc= is given twice");
    first = false;
    if (key == "fc") w.link_path = value;
    else if (key == "console") w.console_path = value;
    else if (key == "can") {
      if (value.size() > 15) return fail("can=" + value + ": an interface name has at most 15 characters");
      w.can_interface = value;
    } else return fail("unknown key '" + key + "' (fc, console, can)");
  }
  if (w.console_path.empty())
    return fail("console=DEV2 is missing: the rig types the mission on the FC's console (USART3)");
  o.fc_device = w;
  return true;
}

using rig::scenario::parse_u64;  // the same digits a scenario's seed takes

// --firmware host|board|fc=K,detector=K
bool parse_firmware_kinds(const std::string& text, Options& o, std::string& error) {
  auto kind = [&](const std::string& k, bool& board) {
    if (k == "host" || k == "board") {
      board = k == "board";
      return true;
    }
    error = "--firmware '" + text + "': '" + k + "' is neither host nor board";
    return false;
  };
  if (text == "host" || text == "board") {
    o.fc_board = o.detector_board = text == "board";
  } else {
    size_t at = 0;
    while (at <= text.size()) {
      const size_t comma = std::min(text.find(',', at), text.size());
      const std::string item = text.substr(at, comma - at);
      const size_t eq = item.find('=');
      const std::string who = item.substr(0, eq);
      if (eq == std::string::npos || (who != "fc" && who != "detector")) {
        error = "--firmware '" + text + "': expected host, board or fc=KIND,detector=KIND";
        return false;
      }
      if (!kind(item.substr(eq + 1), who == "fc" ? o.fc_board : o.detector_board)) return false;
      at = comma + 1;
    }
  }
  return true;
}

bool parse(int argc, char** argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      o.help_for = o.command;  // "run --help": run's part of the help
      o.command = "help";
      return true;
    }
    const bool takes_value = a == "--fixtures" || a == "--seed" || a == "--out" ||
                             a == "--firmware-dir" || a == "--quantum-us" || a == "--seeds" ||
                             a == "--min-pass" || a == "--max-collisions" || a == "--duration-s" ||
                             a == "--save-camera-every" || a == "--firmware" || a == "--board-image" ||
                             a == "--mavlink-udp" || a == "--tap" || a == "-j" ||
                             a == "--max-behind-ms" || a == "--realtime-step-load-us" || a == "--board" ||
                             a == "--board-threads";
    if (takes_value && i + 1 >= argc) {
      error = a + " needs a value";
      return false;
    }
    if (a == "--fixtures") {
      o.fixtures = argv[++i];
    } else if (a == "--out") {
      o.out_dir = argv[++i];
    } else if (a == "--firmware-dir") {
      o.firmware_dir = argv[++i];
    } else if (a == "--firmware") {
      if (!parse_firmware_kinds(argv[++i], o, error)) return false;
    } else if (a == "--board-image") {
      const std::string v = argv[++i];
      if (v.rfind("fc=", 0) == 0 && v.size() > 3) {
        o.fc_board_image = v.substr(3);
      } else if (v.rfind("detector=", 0) == 0 && v.size() > 9) {
        o.detector_board_image = v.substr(9);
      } else {
        error = "--board-image '" + v + "': expected fc=PATH or detector=PATH";
        return false;
      }
    } else if (a == "--seed") {
      uint64_t v = 0;
      if (!parse_u64(argv[++i], UINT64_MAX, v)) {
        error = std::string("--seed '") + argv[i] + "': expected a non-negative integer";
        return false;
      }
      o.seed = v;
    } else if (a == "--duration-s") {
      char* end = nullptr;
      const double v = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(v >= 0.01 && v <= 3600.0)) {
        error = std::string("--duration-s '") + argv[i] + "': expected seconds in [0.01, 3600]";
        return false;
      }
      o.duration_s = v;
    } else if (a == "--save-camera-every") {
      uint64_t v = 0;
      if (!parse_u64(argv[++i], 1000000, v)) {
        error = std::string("--save-camera-every '") + argv[i] + "': expected a count";
        return false;
      }
      o.save_camera_every = static_cast<uint32_t>(v);
    } else if (a == "--tap") {
      const std::string v = argv[++i];
      const size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == v.size()) {
        error = "--tap '" + v + "': expected LINK=PATH (e.g. detector_fc=/tmp/detector_fc)";
        return false;
      }
      o.taps.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--mavlink-udp") {
      uint64_t v = 0;
      if (!parse_u64(argv[++i], 65535, v) || v == 0) {
        error = std::string("--mavlink-udp '") + argv[i] + "': expected a UDP port in 1..65535";
        return false;
      }
      o.mavlink_udp_port = static_cast<uint16_t>(v);
    } else if (a == "--seeds" || a == "--min-pass" || a == "--max-collisions") {
      uint64_t v = 0;
      if (!parse_u64(argv[++i], 100000, v) || (a == "--seeds" && v == 0)) {
        error = a + " '" + argv[i] + "': expected a count";
        return false;
      }
      if (a == "--seeds")
        o.seeds = v;
      else if (a == "--min-pass")
        o.min_pass = v;
      else
        o.max_collisions = v;
    } else if (a == "-j") {
      uint64_t v = 0;
      if (!parse_u64(argv[++i], 4096, v) || v == 0) {
        error = std::string("-j '") + argv[i] + "': expected 1..4096";
        return false;
      }
      o.jobs = static_cast<unsigned>(v);
    } else if (a == "--board") {
      if (!parse_board(argv[++i], o, error)) return false;
    } else if (a == "--realtime") {
      o.realtime = true;
    } else if (a == "--max-behind-ms" || a == "--realtime-step-load-us") {
      uint64_t v = 0;
      const bool bound = a == "--max-behind-ms";
      if (!parse_u64(argv[++i], bound ? 60000 : 1000000, v) || (bound && v == 0)) {
        error = a + " '" + argv[i] + "': expected " + (bound ? "milliseconds in 1..60000" : "microseconds in 0..1000000");
        return false;
      }
      (bound ? o.max_behind_ms : o.realtime_step_load_us) = static_cast<uint32_t>(v);
    } else if (a == "--board-threads") {
      uint64_t v = 0;
      if (!parse_u64(argv[++i], 2, v) || v < 1) {
        error = std::string("--board-threads '") + argv[i] + "': expected 1 or 2";
        return false;
      }
      o.board_threads = static_cast<unsigned>(v);  // checked 1..2 above
    } else if (a == "--quantum-us") {
      uint64_t v = 0;
      if (!parse_u64(argv[++i], 100000, v) || v < 1000 || v % 1000 != 0) {
        error = std::string("--quantum-us '") + argv[i] + "': expected a multiple of 1000 up to 100000";
        return false;
      }
      o.quantum_us = static_cast<uint32_t>(v);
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

// Where a scenario argument may be: a file by that path, else (for a bare
// name) the shipped scenario of that name. A folder of that name, such as
// an earlier --out, is not a scenario.
std::vector<std::string> scenario_candidates(const std::string& name, const std::string& fixtures) {
  std::vector<std::string> c{name};
  if (name.find('/') == std::string::npos)
    c.push_back((fs::path(fixtures) / "scenarios" / (name + ".yaml")).string());
  return c;
}

std::string resolve_scenario(const std::string& name, const std::string& fixtures) {
  for (const auto& c : scenario_candidates(name, fixtures))
    if (fs::is_regular_file(c)) return c;
  return name;  // load_scenario_named reports it, with every path tried
}

// Loads a scenario argument; when no file is there, the error lists every
// path that was tried.
std::optional<rig::scenario::Scenario> load_scenario_named(const std::string& name, const Options& o,
                                                          rig::scenario::Diagnostics& diag) {
  const std::string path = resolve_scenario(name, o.fixtures);
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    std::string tried;
    for (const auto& c : scenario_candidates(name, o.fixtures)) tried += (tried.empty() ? "" : ", ") + c;
    diag.errors.push_back("no scenario '" + name + "': no file at " + tried);
    return std::nullopt;
  }
  auto s = rig::scenario::load_scenario(path, o.fixtures, diag);
  if (!s) return s;
  // The vehicle file is part of the scenario: check reads it as a run would.
  try {
    (void)rig::world::load_vehicle_params(s->vehicle_file);
  } catch (const rig::world::VehicleFileError& e) {
    for (const auto& p : e.problems()) diag.errors.push_back(p);
    return std::nullopt;
  }
  return s;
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
    if (load_scenario_named(a, o, diag)) {
      std::printf("%s: ok\n", path.c_str());
    } else {
      std::fprintf(stderr, "%s", diag.joined().c_str());
      ++bad;
    }
  }
  return bad == 0 ? 0 : 1;
}

std::string self_directory(const char* argv0) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return (ec ? fs::path(argv0) : self).parent_path().string();
}

// Runs one trial and prints its verdict; 0 pass, 1 fail or could not start.
// collided (if given) is set when the trial ran and its vehicle hit something.
int run_one(const Options& o, const char* argv0, const std::string& name,
            std::optional<uint64_t> seed, const std::string& out_dir, bool* collided = nullptr) {
  rig::scenario::Diagnostics diag;
  const auto scenario = load_scenario_named(name, o, diag);
  if (!scenario) {
    std::fprintf(stderr, "%s", diag.joined().c_str());
    return 1;
  }
  rig::scenario::Scenario sc = *scenario;
  if (o.duration_s) sc.duration_s = *o.duration_s;
  rig::trial::TrialOptions t;
  t.out_dir = out_dir.empty() ? "out/" + scenario->name : out_dir;
  t.seed = seed;
  t.quantum_us = o.quantum_us;
  t.save_camera_every = o.save_camera_every;
  t.mavlink_udp_port = o.mavlink_udp_port;
  const std::string dir = o.firmware_dir.empty() ? self_directory(argv0) : o.firmware_dir;
  t.fc_executable = dir + "/fc-firmware";
  t.detector_executable = dir + "/lgmd-detector";
  if (o.fc_board) t.fc_board_image = o.fc_board_image;
  if (o.detector_board) t.detector_board_image = o.detector_board_image;
  t.board_threads = o.board_threads.value_or(2);
  // A first Ctrl-C (or SIGTERM) ends the trial at the next quantum with its
  // logs flushed and a verdict that says so; a second one ends the rig.
  static volatile sig_atomic_t interrupted = 0;
  interrupted = 0;
  rig::process::install_termination_handlers();
  rig::process::set_interrupt_sink(&interrupted);
  t.interrupt = &interrupted;
  t.taps = o.taps;
  t.realtime = o.realtime;
  t.detector_device = o.detector_device;
  t.fc_device = o.fc_device;
  if (o.max_behind_ms) t.max_behind_ms = *o.max_behind_ms;
  if (o.realtime_step_load_us) t.realtime_step_load_us = *o.realtime_step_load_us;
  // Before the first quantum, for whoever points a monitor or a ground station at it.
  t.announce = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  std::string error;
  const auto report = rig::trial::run_trial(sc, t, error);
  rig::process::set_interrupt_sink(nullptr);
  if (!report) {
    std::fprintf(stderr, "lgmd-rig run %s: %s\n", scenario->name.c_str(), error.c_str());
    return 1;
  }
  const auto& out = report->outcome;
  if (collided != nullptr) *collided = !out.collisions.empty();
  std::printf("%s (seed %llu): %s\n", scenario->name.c_str(),
              static_cast<unsigned long long>(out.seed), report->verdict.passed ? "PASS" : "FAIL");
  for (const auto& why : report->verdict.reasons) std::printf("  - %s\n", why.c_str());
  for (const auto& f : out.faults_not_applied)
    std::printf("  WARNING: fault configured but never applied: %s (verdict.json faults_not_applied)\n", f.c_str());
  for (const auto& p : out.process_faults)
    std::printf("  PROCESS FAULT %s %s (at_s %.3f): %s\n", p.firmware.c_str(), p.fault.c_str(), p.at_s, p.what.c_str());
  std::printf("  collided: %s, min clearance %.3f m (%s), escapes:", out.collisions.empty() ? "no" : "yes",
              out.min_clearance_m, out.min_clearance_to.c_str());
  if (out.escapes.empty()) std::printf(" none");
  for (const auto& e : out.escapes) {
    // acted on: the FC reported it flew it; else the FC's reason, or no report at all
    const std::string why = e.acted      ? ""
                            : e.reported ? std::string("(not acted on: ") + protocols::to_string(e.fc_decision) + ")"
                                         : "(unknown: no report received)";
    std::printf(" %s@%.2fs%s", protocols::to_string(e.command), e.t_s, why.c_str());
  }
  std::printf("\n  %.1f s simulated in %.1f s (%.1fx real time; physics %.2f s, render %.2f s, "
              "firmware quanta %.2f s [fc cpu %.2f s, detector cpu %.2f s], links+logs %.2f s)\n",
              out.sim_time_s, out.wall_time_s, out.wall_time_s > 0 ? out.sim_time_s / out.wall_time_s : 0.0,
              report->physics_s, report->render_s, report->firmware_s, report->fc_cpu_s,
              report->detector_cpu_s, report->other_s);
  for (const auto& f : out.firmwares)
    if (f.has_emulation)
      std::printf("  %s board: %.1f M instructions per simulated second, awake %.1f %% of %.0f MHz cycles "
                  "(the rest asleep in WFI; %.1f %% fast-forwarded in wait loops), stack high-water %u of %u bytes\n",
                  f.name.c_str(), f.per_powered_s(f.instructions) * 1e-6, 100.0 * f.awake_fraction(),
                  f.core_hz * 1e-6, 100.0 * f.share_of_cycles(f.poll_skipped_cycles), f.stack_high_water_bytes,
                  f.stack_bytes);
  if (o.detector_board) {
    const auto& c = report->detector_cycles;
    if (c.read)
      std::printf("  detector board: C-LGMD %.0f cycles per frame on the M4 (mean of %u frames, max %u; one "
                  "emulated cycle per instruction: a lower bound)\n",
                  c.mean(), c.frames_processed, c.max);
    else
      std::printf("  detector board: C-LGMD cycles per frame not read: %s\n", c.why_not.c_str());
    for (const auto& [counter, n] : out.counters)
      if (counter.rfind("detector_dcmi_", 0) == 0)
        std::printf("  %s %llu\n", counter.c_str(), static_cast<unsigned long long>(n));
  }
  if (out.realtime.on)
    std::printf("  realtime (not deterministic): %llu world steps, %llu late by more than a step, worst %.3f ms "
                "late, bound %.0f ms\n",
                static_cast<unsigned long long>(out.realtime.steps), static_cast<unsigned long long>(out.realtime.late_steps),
                static_cast<double>(out.realtime.worst_late_us) * 1e-3,
                static_cast<double>(out.realtime.max_behind_us) * 1e-3);
  if (o.mavlink_udp_port) {
    uint64_t sent = 0, failed = 0;
    for (const auto& [counter, n] : out.counters) {
      if (counter == "mavlink_udp_datagrams_sent") sent = n;
      if (counter == "mavlink_udp_datagrams_failed") failed = n;
    }
    std::printf("  MAVLink to 127.0.0.1:%u: %llu datagrams sent, %llu refused or dropped\n", *o.mavlink_udp_port,
                static_cast<unsigned long long>(sent), static_cast<unsigned long long>(failed));
  }
  std::printf("  outputs in %s/ (verdict.json, timeline.csv, trajectory.png, potentials.png, logs)\n",
              report->out_dir.c_str());
  if (!report->verdict_error.empty()) {
    std::fprintf(stderr, "lgmd-rig run %s: verdict.json not written: %s\n", scenario->name.c_str(),
                 report->verdict_error.c_str());
    return 1;
  }
  if (out.interrupted_by_signal != 0) return 128 + out.interrupted_by_signal;
  return report->verdict.passed ? 0 : 1;
}

int run(const Options& o, const char* argv0) {
  if (o.args.size() > 1) {
    std::fprintf(stderr, "lgmd-rig run: one scenario at a time (sweep runs several)\n");
    return 2;
  }
  if (!o.realtime && (o.max_behind_ms || o.realtime_step_load_us || o.any_board())) {
    std::fprintf(stderr, "lgmd-rig run: --max-behind-ms, --realtime-step-load-us and --board need --realtime\n");
    return 2;
  }
  return run_one(o, argv0, o.args.empty() ? RIG_DEFAULT_SCENARIO : o.args[0], o.seed, o.out_dir);
}

rig::campaign::CommonOptions common_options(const Options& o, const char* argv0) {
  rig::campaign::CommonOptions c;
  c.rig_executable = self_directory(argv0) + "/lgmd-rig";
  c.fixtures_dir = o.fixtures;
  c.firmware_dir = o.firmware_dir;
  c.out_dir = o.out_dir;
  c.jobs = o.jobs;
  c.quantum_us = o.quantum_us;
  c.duration_s = o.duration_s;
  c.save_camera_every = o.save_camera_every;
  return c;
}

int sweep(const Options& o, const char* argv0) {
  if (o.args.empty()) {
    std::fprintf(stderr, "lgmd-rig sweep: name at least one scenario\n");
    return 2;
  }
  if (o.mavlink_udp_port || !o.taps.empty()) {
    // Trials at once would interleave their vehicles on one port or tap.
    std::fprintf(stderr, "lgmd-rig sweep: --mavlink-udp and --tap are for `run` only\n");
    return 2;
  }
  if (o.realtime || o.max_behind_ms || o.realtime_step_load_us || o.any_board()) {
    // Trials at once would share the cores a wall-clock trial must keep up on.
    std::fprintf(stderr, "lgmd-rig sweep: --realtime is for `run` only\n");
    return 2;
  }
  rig::campaign::CommonOptions c = common_options(o, argv0);
  if (o.fc_board || o.detector_board) {
    // Every trial runs the same images: checked once here, by absolute path
    // (the trials run in their own folders).
    rig::campaign::PlanFirmware firmware;
    firmware.fc_board = o.fc_board;
    firmware.detector_board = o.detector_board;
    for (const auto& [who, on, path, out] :
         {std::tuple{"fc", o.fc_board, o.fc_board_image, &firmware.fc_image},
          std::tuple{"detector", o.detector_board, o.detector_board_image, &firmware.detector_image}}) {
      if (!on) continue;
      std::error_code ec;
      const std::filesystem::path p = std::filesystem::absolute(path, ec);
      if (ec || !std::filesystem::is_regular_file(p, ec)) {
        std::fprintf(stderr, "lgmd-rig sweep: --board-image %s=%s: no such file (scripts/board-size.sh builds the images)\n",
                     who, path.c_str());
        return 2;
      }
      *out = p.string();
    }
    c.trial_args = firmware.trial_args();  // the words a plan's firmware field gives its trials
  }
  if (o.board_threads) c.trial_args.insert(c.trial_args.end(), {"--board-threads", std::to_string(*o.board_threads)});
  return rig::campaign::sweep_command(o.args, o.seeds, o.min_pass, o.max_collisions, c);
}

}  // namespace

int main(int argc, char** argv) {
  // The bring-up tools parse their own options (rig/bringup/commands.hpp).
  if (argc > 1 && rig::bringup::is_bringup_command(argv[1])) return rig::bringup::run_bringup_command(argc - 1, argv + 1);
  Options o;
  std::string error;
  if (argc > 1 && std::string(argv[1]) == "campaign") {  // its own options (-j, --shard): rig/campaign
    rig::campaign::CommonOptions c = common_options(o, argv[0]);
    c.save_camera_every.reset();  // the plan's (default 0)
    return rig::campaign::campaign_command(std::vector<std::string>(argv + 2, argv + argc), c);
  }
  if (!parse(argc, argv, o, error)) {
    std::fprintf(stderr, "lgmd-rig: %s\n\n%s%s", error.c_str(), kUsage, rig::bringup::bringup_usage());
    return 2;
  }
  if (o.command == "help") {
    const std::string help = usage_of(o.help_for);
    std::printf("%s%s", help.c_str(), help == kUsage ? rig::bringup::bringup_usage() : "");
    return 0;
  }
  if (o.command == "list") return list_scenarios(o);
  if (o.command == "check") return check_scenarios(o);
  if (o.command == "run") return run(o, argv[0]);
  if (o.command == "sweep") return sweep(o, argv[0]);
  std::fprintf(stderr, "lgmd-rig: unknown command '%s'\n\n%s%s", o.command.c_str(), kUsage,
               rig::bringup::bringup_usage());
  return 2;
}
