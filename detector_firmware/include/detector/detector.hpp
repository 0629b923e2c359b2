#pragma once
// The detector board's firmware: camera in, C-LGMD, results out.
//
//   set-up   OV7670 over SCCB (ov7670_setup.hpp), then the DCMI port at
//            160x120 YUV422; on failure: status camera_not_configured,
//            heartbeats go on, set-up is retried every camera_retry_us.
//   frame    newest complete frame -> Y (in place) -> box down-sampling to the
//            model size (luma_downsample.hpp) -> lgmd::Model -> one LgmdResult
//            frame on USART1 (protocols/detector_link.hpp).
//   params   an LgmdParamSet on the link's RX (protocols/detector_link.hpp)
//            is checked with lgmd::check_params() (param_message.hpp) and,
//            when in range, applied at the top of the next step(), so always
//            between two frames, never inside one. Applying reconfigures the
//            model, which resets its state (the next frame is a first frame:
//            P_0 = 0, no spike history): a history built under other
//            thresholds, windows or normalisation would mix two models in
//            one decision. The same set again (equal seq and parameters: a
//            sender's retry after a lost ack) is acknowledged without a
//            reset. A rejected set leaves the parameters in force untouched.
//            Every set gets one LgmdParamAck, queued like a result.
//   watch    no frame for stall_after_us: status camera_stalled (a heartbeat
//            goes out at once); after camera_retry_us the camera is set up again.
//   boot     the first step() sends a heartbeat at once, and every heartbeat's
//            uptime_us counts from this boot: the FC learns of a (re)start
//            within one poll of it, as an uptime that went back, and sends
//            its parameter set again (the set lives in RAM only).
//   time     processing_time_us = HAL clock at result ready - the frame's
//            VSYNC time. On the board the clock runs while the model computes;
//            on the host in lockstep simulated time moves only in waits, so
//            the figure is the poll latency alone and is the same on every
//            run. Compute time proper is measured with hal::CycleCounter
//            (DWT->CYCCNT on the board; on the host whatever the port
//            defines) and kept in DetectorStats for reporting.
//
// The loop never blocks on the camera or the link: step() does what is due
// and returns; run() sleeps between steps until the board stops.
#include <cstdint>

#include "detector/detector_params.hpp"
#include "detector/detector_stats.hpp"
#include "detector/luma_downsample.hpp"
#include "detector/param_message.hpp"
#include "detector/ov7670_setup.hpp"
#include "detector/tx_queue.hpp"
#include "hal/board.hpp"
#include "lgmd/model.hpp"
#include "protocols/detector_link.hpp"

namespace detector {

enum class DetectorInit : uint8_t {
  ok = 0,
  no_link,       // the result USART is not wired: nothing can be reported
  no_camera,     // no DCMI port or SCCB bus (reported as camera_not_configured)
  bad_params,    // model size or parameters rejected by lgmd::Model
};

// The down-sampled model input is held here; a model of the camera's own
// size (160x120) reads the frame in place and needs none. Bounded so that the
// whole Detector fits the STM32F407's 64 KiB CCM beside nothing else
// (detector/memory_budget.hpp), leaving the SRAM to the DCMI buffers.
constexpr uint16_t kMaxDownsampledWidth = 128;
constexpr uint16_t kMaxDownsampledHeight = 96;

class Detector {
 public:
  Detector(hal::Board& board, const DetectorParams& params);

  DetectorInit init();
  // One pass of the main loop at the current time.
  void step();
  // init(), then step() every poll_us while the board runs. Returns 0 when the
  // board stopped, or a non-zero DetectorInit when nothing could start.
  int run();

  uint16_t status() const;
  const DetectorStats& stats() const { return stats_; }
  const lgmd::Model& model() const { return model_; }
  // The parameter set in force: its seq (0: compiled-in) and CRC as acked.
  uint32_t applied_param_seq() const { return applied_seq_; }
  uint16_t applied_param_crc() const { return applied_crc_; }
  protocols::DetectorLinkStats link_rx_stats() const { return rx_.stats(); }

 private:
  void setup_camera();
  void process_frame(const hal::FrameView& frame);
  void send_heartbeat();
  void queue(const uint8_t* frame, size_t n);
  void receive();
  void on_param_set(const protocols::LgmdParamSet& set);

  hal::Board& board_;
  DetectorParams params_;
  hal::Uart* link_ = nullptr;
  hal::I2cMaster* sccb_ = nullptr;
  hal::Camera* camera_ = nullptr;

  lgmd::Model model_;
  LumaDownsampler downsampler_;
  uint8_t model_input_[kMaxDownsampledWidth * kMaxDownsampledHeight] = {};
  TxQueue tx_;
  protocols::DetectorLinkDecoder rx_;
  uint32_t applied_seq_ = 0;
  uint32_t model_frames_ = 0;  // frames since the model was last configured (model_warming_up)
  uint16_t applied_crc_ = 0;

  bool camera_ready_ = false;
  bool stalled_ = false;
  bool overrun_since_heartbeat_ = false;
  bool tx_overflow_since_heartbeat_ = false;
  hal::TimeUs last_frame_us_ = 0;     // VSYNC of the last frame, or stream start
  hal::TimeUs next_setup_us_ = 0;
  hal::TimeUs next_heartbeat_us_ = 0;
  hal::TimeUs boot_us_ = 0;  // the HAL clock at init(): uptime counts from here
  uint32_t camera_dropped_seen_ = 0;
  DetectorStats stats_{};
};

}  // namespace detector
