#pragma once
// Command line of lgmd-openloop:
//   lgmd-openloop VIDEO --csv OUT.csv [--size WxH] [--params FILE] [--plot OUT.png]
//                 [--loop N] [--firmware host|board|PATH] [--board-image ELF]
//                 [--stop-after-frames N] [--no-camera]
#include <cstdint>
#include <string>

namespace tools::openloop {

struct OpenloopOptions {
  std::string video;
  std::string csv_path;
  std::string params_path;   // empty: the firmware's compiled-in flight set; else Params{} + FILE, sent to it
  std::string plot_path;     // empty: no plot
  int width = 99;
  int height = 72;
  uint32_t loops = 1;        // plays of the video, >= 1
  // What runs the detector: its host build as a process (`firmware`, empty:
  // the lgmd-detector beside lgmd-openloop) or its board image in the
  // STM32F407 emulator (`board_image`, relative to the working directory,
  // where scripts/board-size.sh puts it).
  enum class FirmwareKind : uint8_t { host, board };
  FirmwareKind firmware_kind = FirmwareKind::host;
  std::string firmware;
  std::string board_image = "build-arm/bin/lgmd-detector.elf";
  // Board only: print the image's N functions that executed the most
  // instructions (emulators/stm32f4/profile.hpp); 0: no profile.
  uint32_t profile_rows = 0;
  // Fault knobs for trials: the camera stops streaming after N frames (0 =
  // never); the camera does not answer SCCB at all.
  uint32_t stop_after_frames = 0;
  bool no_camera = false;
  bool help = false;
};

std::string openloop_usage();
// False with `error` naming the bad argument.
bool parse_openloop_options(int argc, const char* const* argv, OpenloopOptions& out,
                            std::string& error);

}  // namespace tools::openloop
