#include "detector/detector.hpp"

namespace detector {

Detector::Detector(hal::Board& board, const DetectorParams& params)
    : board_(board), params_(params) {}

DetectorInit Detector::init() {
  link_ = board_.usart(params_.link_usart);
  sccb_ = board_.i2c(params_.sccb_i2c);
  camera_ = board_.camera();
  const bool in_place = params_.model_width == kCameraWidth && params_.model_height == kCameraHeight;
  if (!in_place && (params_.model_width > kMaxDownsampledWidth ||
                    params_.model_height > kMaxDownsampledHeight))
    return DetectorInit::bad_params;
  if (!model_.configure(params_.model, params_.model_width, params_.model_height))
    return DetectorInit::bad_params;
  if (!downsampler_.configure(kCameraWidth, kCameraHeight, params_.model_width,
                              params_.model_height))
    return DetectorInit::bad_params;
  applied_seq_ = 0;
  applied_crc_ = protocols::lgmd_param_set_crc(to_param_set(params_.model, 0));
  const hal::TimeUs now = board_.clock().now_us();
  // On the board the clock starts at reset; a host process restarted by the
  // rig starts with the world's time, so uptime is measured from here.
  boot_us_ = now;
  next_heartbeat_us_ = now;  // the boot announcement, on the first step
  next_setup_us_ = now;
  if (link_ == nullptr) return DetectorInit::no_link;
  if (sccb_ == nullptr || camera_ == nullptr) return DetectorInit::no_camera;
  return DetectorInit::ok;
}

uint16_t Detector::status() const {
  namespace st = protocols::detector_status;
  uint16_t s = 0;
  if (!camera_ready_) s |= st::camera_not_configured;
  if (stalled_) s |= st::camera_stalled;
  if (overrun_since_heartbeat_) s |= st::frame_overrun;
  if (tx_overflow_since_heartbeat_) s |= st::link_tx_overflow;
  if (model_frames_ < 2) s |= st::model_warming_up;
  return s;
}

void Detector::setup_camera() {
  ++stats_.camera_setups;
  camera_ready_ = false;
  if (camera_ != nullptr) camera_->stop();
  hal::Clock& clock = board_.clock();
  stats_.last_setup = setup_ov7670(*sccb_, clock);
  if (stats_.last_setup.status == CameraSetupStatus::ok &&
      camera_->start(hal::CameraFormat{kCameraWidth, kCameraHeight, hal::PixelFormat::yuv422}) ==
          hal::Status::ok) {
    camera_ready_ = true;  // stalled_ stays until a frame really arrives
    last_frame_us_ = clock.now_us();
    camera_dropped_seen_ = camera_->stats().dropped;
  } else {
    ++stats_.camera_setup_failures;
    next_setup_us_ = clock.now_us() + params_.camera_retry_us;
  }
}

void Detector::queue(const uint8_t* frame, size_t n) {
  if (n == 0 || !tx_.push(frame, n)) {
    ++stats_.link_tx_dropped;
    tx_overflow_since_heartbeat_ = true;
  }
}

void Detector::receive() {
  using Event = protocols::DetectorLinkDecoder::Event;
  uint8_t buf[64];
  for (size_t n = link_->read(buf, sizeof buf); n > 0; n = link_->read(buf, sizeof buf)) {
    for (size_t i = 0; i < n; ++i) {
      // Anything but a parameter set is counted by the decoder and ignored:
      // nothing else is meant for the detector.
      for (Event e = rx_.push(buf[i]); e != Event::none; e = rx_.poll())
        if (e == Event::lgmd_param_set) on_param_set(rx_.param_set());
    }
  }
}

void Detector::on_param_set(const protocols::LgmdParamSet& set) {
  ++stats_.param_sets_received;
  protocols::LgmdParamAck ack;
  ack.seq = set.seq;
  const uint16_t crc = protocols::lgmd_param_set_crc(set);
  if (set.seq == applied_seq_ && crc == applied_crc_ && set.seq != 0) {
    ack.result = protocols::ParamAckResult::accepted;  // a retry: in force already, no reset
  } else {
    lgmd::Params next;
    const ParamCheck check = from_param_set(set, params_.model, next);
    ack.result = check.result;
    ack.field = check.field;
    if (check.result == protocols::ParamAckResult::accepted) {
      if (model_.configure(next, params_.model_width, params_.model_height)) {
        params_.model = next;
        applied_seq_ = set.seq;
        applied_crc_ = crc;
        model_frames_ = 0;
        ++stats_.param_sets_applied;
      } else {
        // Unreachable while check_params() is the model's whole check; kept
        // so that the board never runs unconfigured.
        (void)model_.configure(params_.model, params_.model_width, params_.model_height);
        model_frames_ = 0;
        ack.result = protocols::ParamAckResult::model_refused;
      }
    }
    if (ack.result != protocols::ParamAckResult::accepted) ++stats_.param_sets_rejected;
  }
  ack.params_crc = applied_crc_;
  ack.applied_seq = applied_seq_;
  uint8_t buf[protocols::kLgmdParamAckFrameBytes];
  queue(buf, protocols::encode_lgmd_param_ack(ack, buf, sizeof buf));
  ++stats_.param_acks_sent;
}

void Detector::send_heartbeat() {
  protocols::Heartbeat hb;
  hb.uptime_us = board_.clock().now_us() - boot_us_;
  hb.status = status();
  hb.frames_captured = stats_.frames_captured;
  hb.frames_processed = stats_.frames_processed;
  hb.frames_dropped = camera_ != nullptr ? camera_->stats().dropped : 0;
  hb.link_tx_dropped = stats_.link_tx_dropped;
  uint8_t buf[protocols::kHeartbeatFrameBytes];
  queue(buf, protocols::encode_heartbeat(hb, buf, sizeof buf));
  ++stats_.heartbeats_sent;
  overrun_since_heartbeat_ = false;
  tx_overflow_since_heartbeat_ = false;
  next_heartbeat_us_ = board_.clock().now_us() + params_.heartbeat_us;
}

void Detector::process_frame(const hal::FrameView& frame) {
  ++stats_.frames_captured;
  if (frame.width != kCameraWidth || frame.height != kCameraHeight ||
      frame.format != hal::PixelFormat::yuv422 || frame.data == nullptr) {
    ++stats_.frames_rejected;
    return;
  }
  const uint32_t c0 = board_.cycles().cycles();
  const uint8_t* luma = frame.data;  // YUYV: Y on the even bytes (TSLB/COM13 as set up)
  const uint8_t* input = luma;
  uint32_t stride = frame.stride_bytes, step = 2;
  if (params_.model_width != kCameraWidth || params_.model_height != kCameraHeight) {
    downsampler_.run(luma, frame.stride_bytes, 2, model_input_);
    input = model_input_;
    stride = params_.model_width;
    step = 1;
  }
  const lgmd::FrameResult& r = model_.process(input, stride, step);
  const uint32_t compute = board_.cycles().cycles() - c0;
  stats_.last_compute_cycles = compute;
  if (compute > stats_.max_compute_cycles) stats_.max_compute_cycles = compute;
  stats_.total_compute_cycles += compute;
  ++stats_.frames_processed;
  ++model_frames_;

  protocols::LgmdResult out;
  out.seq = frame.sequence;
  out.capture_time_us = frame.captured_us;
  out.u_potential = r.u;
  out.d_potential = r.d;
  out.l_potential = r.l;
  out.r_potential = r.r;
  out.kappa = r.kappa;
  out.ffi = r.ffi;
  out.spike = r.spike;
  out.collision = r.collision;
  out.ffi_active = r.ffi_active;
  out.escape = r.command;
  out.status = status();
  const hal::TimeUs now = board_.clock().now_us();
  const hal::TimeUs latency = now > frame.captured_us ? now - frame.captured_us : 0;
  out.processing_time_us = latency > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(latency);
  uint8_t buf[protocols::kLgmdResultFrameBytes];
  queue(buf, protocols::encode_lgmd_result(out, buf, sizeof buf));
  ++stats_.results_sent;
}

void Detector::step() {
  hal::Clock& clock = board_.clock();
  if (link_ != nullptr) receive();  // parameters first: between frames
  if (!camera_ready_ && sccb_ != nullptr && camera_ != nullptr && clock.now_us() >= next_setup_us_)
    setup_camera();

  if (camera_ready_) {
    hal::FrameView frame;
    if (camera_->acquire(frame)) {
      const uint32_t dropped = camera_->stats().dropped;
      if (dropped != camera_dropped_seen_) {
        overrun_since_heartbeat_ = true;
        camera_dropped_seen_ = dropped;
      }
      last_frame_us_ = frame.captured_us > last_frame_us_ ? frame.captured_us : clock.now_us();
      if (stalled_) stalled_ = false;
      process_frame(frame);
      camera_->release();
    }
    const hal::TimeUs quiet = clock.now_us() - last_frame_us_;
    if (!stalled_ && quiet > params_.stall_after_us) {
      stalled_ = true;
      ++stats_.stalls;
      send_heartbeat();  // say so now, not at the next second
    }
    if (stalled_ && quiet > params_.camera_retry_us) {
      camera_ready_ = false;  // set the camera up again from reset
      next_setup_us_ = clock.now_us();
    }
  }

  if (clock.now_us() >= next_heartbeat_us_) send_heartbeat();
  if (link_ != nullptr) tx_.pump(*link_);
}

int Detector::run() {
  const DetectorInit init_status = init();
  if (init_status == DetectorInit::no_link || init_status == DetectorInit::bad_params) {
    // Nothing can be reported: idle until the board stops (a board never does).
    hal::Clock& clock = board_.clock();
    while (board_.running()) clock.sleep_until_us(clock.now_us() + params_.heartbeat_us);
    return static_cast<int>(init_status);
  }
  hal::Clock& clock = board_.clock();
  hal::TimeUs next = clock.now_us();
  while (board_.running()) {
    step();
    next += params_.poll_us;
    // After a step that overran (a frame's model, the camera set-up) the
    // schedule goes back onto its poll_us grid, not to now + poll_us: off
    // the grid every deadline falls inside a SysTick tick, and the board
    // port's sleep_until_us busy-waits the rest of each tick (about a third
    // of the detector image's cycles in a trial).
    const hal::TimeUs now = clock.now_us();
    if (next <= now) next = (now / params_.poll_us + 1) * params_.poll_us;
    clock.sleep_until_us(next);
  }
  return 0;
}

}  // namespace detector
