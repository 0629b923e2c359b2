#pragma once
// lgmd-openloop's work, callable from tests: the detector firmware process,
// its camera fed from a video, its USART decoded, lgmd-replay's CSV (+ plot).
//
// Per run:
//   1. the camera shm (160x120 YUV422, the mode the firmware configures) and
//      the firmware: its host build as a process (rig/process) with USART1
//      on a PTY and I2C2 carried over the rig-internal sensor bus to the
//      OV7670 emulator, or its board image in the STM32F407 emulator
//      (rig/board, wired as a trial's detector bench wires it: SCCB on I2C2,
//      the shm's frames into the DCMI); either is a firmware endpoint;
//   2. quanta of simulated time: each ends at the next camera VSYNC (or 10 ms
//      on); frames are rendered by the stimulus injector (replay's reader at
//      the model size, replicate optics) and named in the grant;
//   3. --params FILE: the set goes to the firmware's USART1 RX at t = 0
//      (LgmdParamSet, resent until acked); a rejection or no ack fails the run;
//   4. the frame schedule starts once the firmware has reset and configured
//      the sensor (1 ms without SCCB traffic after the reset), and, with
//      --params, acknowledged the set; the mode it chose must be the shm's;
//      the video plays once per --loop;
//   5. after the last frame and two frame periods, Shutdown; every result is
//      decoded (protocols::DetectorLinkDecoder) and row k is camera frame k.
// Any failure (firmware hang/crash/exit, a frame without its result, a
// decode error) is reported, naming what and where, and leaves no CSV.
#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "tools/openloop/openloop_options.hpp"
#include "protocols/detector_link.hpp"
#include "rig/trial/board_compute_cycles.hpp"
#include "rig/trial/outcome.hpp"

namespace tools::openloop {

struct OpenloopSummary {
  uint32_t frames_sent = 0;
  uint32_t results = 0;
  std::vector<protocols::LgmdResult> decoded;         // in order
  std::vector<uint64_t> result_done_us;               // last byte on the line
  std::vector<uint64_t> frame_vsync_us;               // per frame sent
  std::vector<protocols::Heartbeat> heartbeats;
  std::vector<uint64_t> heartbeat_done_us;
  std::vector<protocols::LgmdParamAck> acks;          // --params: the firmware's answers
  std::vector<uint64_t> ack_done_us;
  rig::trial::ParamUploadRecord params;               // --params: what was sent and acked
  protocols::DetectorLinkStats link{};
  uint64_t end_us = 0;
  std::string firmware_stderr;
  // What ran the detector: "host" or "board"; for a board, the image, its
  // SHA-256 and the C-LGMD's cycles per frame as the image counted them.
  std::string firmware_kind;
  std::string board_image, board_image_sha256;
  rig::trial::BoardComputeCycles compute_cycles;
  double firmware_cpu_s = 0.0;
  // The OV7670 emulator as the firmware left it: register file, SCCB writes
  // (register, value) in order, and the mode they select.
  std::array<uint8_t, 256> sensor_registers{};
  std::vector<std::array<uint8_t, 2>> sccb_writes;
  uint16_t sensor_width = 0, sensor_height = 0;
  uint32_t sensor_frame_period_us = 0;
  bool sensor_yuyv = false;
};

// Exit code: 0 ok, 1 bad input or a failed trial, 2 bad usage.
int run_openloop(const OpenloopOptions& options, std::ostream& out, std::ostream& err,
                 OpenloopSummary* summary = nullptr);

}  // namespace tools::openloop
