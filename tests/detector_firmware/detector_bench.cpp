#include "detector_bench.hpp"
#include <algorithm>

namespace detector_test {

using emulators::bus::Reply;

void BenchClock::sleep_until_us(hal::TimeUs t_us) {
  if (t_us <= now_us_) return;
  bench_.advance_to(t_us);
  now_us_ = t_us;
}

hal::Status BenchSccb::transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                                size_t n_rx, uint32_t timeout_us) {
  const Reply reply = bus_.transfer(clock_.now_us(), addr7, tx, n_tx, rx, n_rx);
  if (reply == Reply::stuck) {
    clock_.sleep_until_us(clock_.now_us() + timeout_us);
    return hal::Status::timeout;
  }
  const size_t bytes = 1 + n_tx + (n_rx > 0 ? 1 + n_rx : 0);
  const hal::TimeUs bits = bytes * 9 + 2;
  clock_.sleep_until_us(clock_.now_us() + (bits * 1'000'000 + clock_hz() - 1) / clock_hz());
  return reply == Reply::ack ? hal::Status::ok : hal::Status::nack;
}

hal::Status BenchCamera::start(const hal::CameraFormat& format) {
  if (format.width == 0 || format.height == 0) return hal::Status::bad_arg;
  format_ = format;
  started_ = true;
  ++starts_;
  return hal::Status::ok;
}

void BenchCamera::deliver(const std::vector<uint8_t>& bytes,
                          const emulators::camera::SensorMode& mode, hal::TimeUs captured_us) {
  if (!started_) return;  // DCMI off: the sensor's frame passes by
  // DMA double buffer: write the slot the firmware does not hold; a frame
  // completed earlier and never taken is superseded (dropped).
  const int slot = held_ ? 1 - held_slot_ : (newest_ < 0 ? 0 : 1 - newest_);
  for (Slot& old : slots_)
    if (old.fresh) {
      old.fresh = false;
      ++stats_.dropped;
    }
  Slot& s = slots_[slot];
  s.bytes = bytes;
  s.view.data = s.bytes.data();
  s.view.width = mode.width;
  s.view.height = mode.height;
  s.view.stride_bytes = uint32_t{mode.width} * 2;
  s.view.format = mode.format == emulators::camera::SensorFormat::yuv422 ? hal::PixelFormat::yuv422
                                                                          : hal::PixelFormat::rgb565;
  s.view.sequence = ++sequence_;
  s.view.captured_us = captured_us;
  s.fresh = true;
  newest_ = slot;
  ++stats_.frames;
}

bool BenchCamera::acquire(hal::FrameView& out) {
  if (!started_ || held_ || newest_ < 0 || !slots_[newest_].fresh) return false;
  slots_[newest_].fresh = false;
  held_ = true;
  held_slot_ = newest_;
  out = slots_[newest_].view;
  return true;
}

size_t BenchUart::write(const uint8_t* data, size_t n) {
  const size_t take = n < tx_free() ? n : tx_free();
  for (size_t i = 0; i < take; ++i) {
    if (fifo_.empty()) shifting_done_us_ = clock_.now_us() + byte_us();
    fifo_.push_back(data[i]);
  }
  stats_.tx_bytes += static_cast<uint32_t>(take);
  return take;
}

size_t BenchUart::read(uint8_t* data, size_t n) {
  size_t k = 0;
  while (k < n && !rx_.empty() && rx_.front().done_us <= clock_.now_us()) {
    data[k++] = rx_.front().byte;
    rx_.pop_front();
  }
  stats_.rx_bytes += static_cast<uint32_t>(k);
  return k;
}

void BenchUart::receive(const std::vector<uint8_t>& bytes, hal::TimeUs first_us) {
  hal::TimeUs t = std::max(first_us, rx_.empty() ? first_us : rx_.back().done_us + byte_us());
  for (uint8_t b : bytes) {
    rx_.push_back({b, t});
    t += byte_us();
  }
}

void BenchUart::drain_to(hal::TimeUs t_us) {
  while (!fifo_.empty() && shifting_done_us_ <= t_us) {
    line_.push_back({fifo_.front(), shifting_done_us_});
    fifo_.pop_front();
    shifting_done_us_ += byte_us();  // back to back while the FIFO holds bytes
  }
}

DetectorBench::DetectorBench(emulators::camera::FrameSource& source,
                             emulators::camera::InjectorOptions options, uint32_t baud)
    : clock_(*this),
      cycles_(clock_),
      sccb_(bus_, clock_),
      uart_(clock_, baud),
      injector_(source, sensor_, options) {
  bus_.attach(sensor_);
}

void DetectorBench::advance_to(hal::TimeUs t_us) {
  for (;;) {
    if (!injector_.started() && camera_.started()) injector_.start(clock_.now_us_);
    if (!injector_.started() || stimulus_ended_) break;
    const hal::TimeUs due = injector_.next_due_us();
    if (due > t_us) break;
    uart_.drain_to(due);
    clock_.now_us_ = due;  // the rig's side runs at the frame's time
    emulators::camera::SensorMode mode;
    const auto outcome = injector_.render(frame_bytes_, mode);
    if (outcome == emulators::camera::InjectOutcome::frame) {
      camera_.deliver(frame_bytes_, mode, due);
      frame_times_.push_back(due);
    } else if (outcome == emulators::camera::InjectOutcome::end_of_stimulus) {
      stimulus_ended_ = true;
      if (stop_at_end_of_stimulus) stop_at_us = due + grace_frames * mode.frame_period_us;
    }
  }
  uart_.drain_to(t_us);
}

Decoded decode_line(const std::vector<LineByte>& line) {
  Decoded d;
  protocols::DetectorLinkDecoder decoder;
  auto take = [&](protocols::DetectorLinkDecoder::Event e, hal::TimeUs t) {
    using E = protocols::DetectorLinkDecoder::Event;
    if (e == E::lgmd_result) {
      d.results.push_back(decoder.lgmd_result());
      d.result_done_us.push_back(t);
    } else if (e == E::heartbeat) {
      d.heartbeats.push_back(decoder.heartbeat());
      d.heartbeat_done_us.push_back(t);
    } else if (e == E::lgmd_param_ack) {
      d.acks.push_back(decoder.param_ack());
      d.ack_done_us.push_back(t);
    }
  };
  for (const LineByte& b : line) {
    take(decoder.push(b.byte), b.done_us);
    for (auto e = decoder.poll(); e != protocols::DetectorLinkDecoder::Event::none; e = decoder.poll())
      take(e, b.done_us);
  }
  d.stats = decoder.stats();
  return d;
}

}  // namespace detector_test
