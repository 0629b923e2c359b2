#pragma once
// One whole-system trial: the Bullet world, both firmware processes in
// lockstep, every emulated peripheral and link, the logs and the verdict.
//
// Per quantum (t, t + q] (q = 2 ms by default, two physics steps;
// quantum_loop.hpp names the phases):
//   1. the emulators' physical faces are set from the true state at t;
//   2. a camera frame whose VSYNC falls in the quantum is rendered from the
//      state at t and named in the detector's grant;
//   3. the detector -> FC bytes due by t + q (link model: baud, faults) are
//      written to the FC's USART2;
//   4. both firmwares run the quantum concurrently (rig/process Lockstep),
//      their sensor transactions served by the emulators;
//   5. the detector's USART1 output enters the link model (and is decoded by
//      the rig for the timeline), the FC's PWM changes drive the ESC models,
//      and the world steps to t + q.
// A firmware that hangs, crashes or exits ends the trial with a verdict that
// names it; so does a collision (after stop_after_collision_s more).
#include <csignal>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rig/endpoint/fc_device_endpoint.hpp"
#include "rig/scenario/scenario.hpp"
#include "rig/trial/board_compute_cycles.hpp"
#include "rig/trial/outcome.hpp"
#include "rig/trial/verdict.hpp"

namespace rig::trial {

struct TrialOptions {
  std::string out_dir;                 // created if missing
  std::optional<uint64_t> seed;        // overrides the scenario's
  std::string fc_executable;           // fc-firmware host build
  std::string detector_executable;     // lgmd-detector host build
  // Non-empty: the FC runs this board image (.elf) in the STM32F407
  // emulator instead of its host build (rig/board).
  std::string fc_board_image;
  // Non-empty: the detector runs this board image in the STM32F407
  // emulator, its DCMI fed the rendered camera frames (rig/board).
  std::string detector_board_image;
  // 2: with both board images, the FC's runs its quanta in a thread of its
  // own, beside the rig's (which runs the detector's); 1: every board
  // quantum in the rig's thread. The logs are the same either way.
  unsigned board_threads = 2;
  // Lockstep quantum: both firmwares run this much simulated time between
  // two synchronisations. 2 ms is one FC control cycle (500 Hz); the cost of
  // a trial is mostly the per-quantum round trip, so longer quanta run
  // faster, at the price of sensor samples up to one quantum old.
  uint32_t quantum_us = 2000;
  uint32_t physics_step_us = 1000;     // Bullet step; the quantum must be a multiple
  uint32_t timeline_period_us = 10000; // one timeline row per period
  uint32_t reply_timeout_ms = 5000;    // wall bound on a firmware's answer
  double stop_after_collision_s = 0.5;
  bool write_plots = true;
  // Every n-th camera frame is saved as out/camera/frame_NNNNN.png (what the
  // detector's sensor saw); 0: none.
  uint32_t save_camera_every = 30;
  // Set: every telemetry message the ground station decodes is also sent,
  // as it arrives, as MAVLink v2 datagrams to 127.0.0.1:port (QGroundControl,
  // MAVProxy; rig/telemetry_out). A datagram the socket refuses (nobody
  // listening, a full buffer) is dropped and counted in verdict.json
  // (mavlink_udp_datagrams_failed), never waited for.
  std::optional<uint16_t> mavlink_udp_port;
  // Live copies of what a link delivers, by link name ("detector_fc": the
  // bytes the FC's USART receives) -> the path of a PTY symlink made for
  // the trial (link_tap.hpp). Counted in verdict.json (tap_LINK_bytes,
  // tap_LINK_dropped_bytes).
  std::vector<std::pair<std::string, std::string>> taps;
  // Wall-clock trial (realtime_loop.hpp): the world steps at wall-clock
  // pace and both firmwares run free on their own clocks; not deterministic.
  bool realtime = false;
  // Realtime: a world step that starts more than this after its due time
  // on the wall clock ends the trial as fallen behind (not judged).
  uint32_t max_behind_ms = 100;
  // Realtime: wall time burnt in every world step (a slowed world, to check
  // the bound); 0 in real use.
  uint32_t realtime_step_load_us = 0;
  // Realtime: the detector is a real board (or a stand-in) on this serial
  // device, its link's end, instead of a host process (device_endpoint.hpp).
  std::string detector_device;
  // Realtime: the FC is a real board running the HIL image (or a stand-in)
  // on two serial devices and a SocketCAN interface, instead of a host
  // process (fc_device_endpoint.hpp). The link's and console's USART
  // numbers and bauds are the trial's; only the paths and the interface
  // are read from here.
  std::optional<endpoint::FcDeviceWiring> fc_device;
  // Told, before the first quantum, each link and where it can be watched.
  std::function<void(const std::string& line)> announce;
  // Set by the caller's SIGINT/SIGTERM handling (rig/process child_guard's
  // interrupt sink): the loop stops at the next quantum, and the trial ends
  // with every log flushed and a verdict saying it did not complete and why.
  volatile sig_atomic_t* interrupt = nullptr;
};

struct TrialReport {
  TrialOutcome outcome;
  Verdict verdict;
  std::string out_dir;
  // Where the wall time went, seconds: physics, render, firmware (waiting
  // in lockstep, sensor-bus service included), links and logs.
  double physics_s = 0, render_s = 0, firmware_s = 0, other_s = 0;
  // CPU time the firmware processes themselves used (user + system, from
  // /proc); firmware_s minus the larger of them is roughly the lockstep IPC.
  double fc_cpu_s = 0, detector_cpu_s = 0;
  // A board detector: the C-LGMD's cycles per frame read from its RAM.
  BoardComputeCycles detector_cycles;
  // Set when verdict.json could not be written (then the folder has no
  // verdict, or the one before the plots' reason was added): the run failed.
  std::string verdict_error;
};

// Runs the trial and writes its outputs. Returns nullopt with `error` set
// when it could not start (a firmware missing, the out dir not writable);
// a trial that starts always ends with a report, whatever went wrong in it.
std::optional<TrialReport> run_trial(const scenario::Scenario& scenario, const TrialOptions& options,
                                     std::string& error);

}  // namespace rig::trial
