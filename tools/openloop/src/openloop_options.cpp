#include "tools/openloop/openloop_options.hpp"

#include <charconv>

#include "tools/replay/replay_options.hpp"

namespace tools::openloop {

std::string openloop_usage() {
  return "usage: lgmd-openloop VIDEO --csv OUT.csv [--size WxH] [--params FILE] [--plot OUT.png]\n"
         "                     [--loop N] [--firmware host|board|PATH] [--board-image ELF]\n"
         "                     [--stop-after-frames N] [--no-camera] [--profile N]\n"
         "Runs the detector firmware (lgmd-detector) as a process in lockstep simulated time,\n"
         "its OV7670 emulated and fed from VIDEO, decodes its USART1 results and writes them\n"
         "as lgmd-replay's CSV (and plot). --loop N plays the video N times.\n"
         "--params FILE: lgmd::Params{} with FILE's keys (as lgmd-replay --params reads it), sent\n"
         "to the firmware over its USART (LgmdParamSet) before the first frame; the run fails\n"
         "unless the firmware acknowledges exactly that set. Without it: the compiled-in flight set.\n"
         "--firmware host (default): the lgmd-detector host build beside lgmd-openloop; PATH: another\n"
         "host build; board: the detector's board image in the STM32F407 emulator, --board-image ELF\n"
         "(default build-arm/bin/lgmd-detector.elf, as scripts/board-size.sh builds it).\n"
         "--profile N (board): at the end, the image's N functions that executed the most\n"
         "instructions, with their share.\n";
}

namespace {

bool parse_u32(const std::string& text, uint32_t& out) {
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && p == end && !text.empty();
}

}  // namespace

bool parse_openloop_options(int argc, const char* const* argv, OpenloopOptions& out,
                            std::string& error) {
  out = OpenloopOptions{};
  bool board_image_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& v) {
      if (i + 1 >= argc) {
        error = "option " + a + " needs a value";
        return false;
      }
      v = argv[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      out.help = true;
      return true;
    } else if (a == "--csv") {
      if (!value(out.csv_path)) return false;
    } else if (a == "--params") {
      if (!value(out.params_path)) return false;
    } else if (a == "--plot") {
      if (!value(out.plot_path)) return false;
    } else if (a == "--firmware") {
      if (!value(v)) return false;
      if (v.empty()) {
        error = "--firmware needs host, board or the path of a host build";
        return false;
      }
      out.firmware_kind = v == "board" ? OpenloopOptions::FirmwareKind::board : OpenloopOptions::FirmwareKind::host;
      out.firmware = v == "board" || v == "host" ? std::string() : v;
    } else if (a == "--board-image") {
      if (!value(out.board_image)) return false;
      board_image_given = true;
    } else if (a == "--size") {
      if (!value(v)) return false;
      if (!tools::replay::parse_size(v, 160, 120, out.width, out.height, error)) {
        error = "--size " + v + ": " + error + " (the detector's model is at most 160x120)";
        return false;
      }
    } else if (a == "--loop") {
      if (!value(v)) return false;
      if (!parse_u32(v, out.loops) || out.loops == 0) {
        error = "--loop " + v + ": expected a count >= 1";
        return false;
      }
    } else if (a == "--stop-after-frames") {
      if (!value(v)) return false;
      if (!parse_u32(v, out.stop_after_frames) || out.stop_after_frames == 0) {
        error = "--stop-after-frames " + v + ": expected a count >= 1";
        return false;
      }
    } else if (a == "--profile") {
      if (!value(v)) return false;
      if (!parse_u32(v, out.profile_rows) || out.profile_rows == 0 || out.profile_rows > 10000) {
        error = "--profile " + v + ": expected a number of functions, 1..10000";
        return false;
      }
    } else if (a == "--no-camera") {
      out.no_camera = true;
    } else if (!a.empty() && a[0] == '-') {
      error = "unknown option " + a;
      return false;
    } else if (out.video.empty()) {
      out.video = a;
    } else {
      error = "unexpected argument '" + a + "' (VIDEO is already '" + out.video + "')";
      return false;
    }
  }
  if (out.profile_rows > 0 && out.firmware_kind != OpenloopOptions::FirmwareKind::board) {
    error = "--profile needs --firmware board (it counts the emulated image's instructions)";
    return false;
  }
  if (board_image_given && out.firmware_kind != OpenloopOptions::FirmwareKind::board) {
    error = "--board-image " + out.board_image + " needs --firmware board";
    return false;
  }
  if (out.video.empty()) {
    error = "missing VIDEO";
    return false;
  }
  if (out.csv_path.empty()) {
    error = "missing --csv OUT.csv";
    return false;
  }
  return true;
}

}  // namespace tools::openloop
