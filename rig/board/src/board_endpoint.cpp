#include "rig/board/board_endpoint.hpp"

#include <time.h>

#include <algorithm>
#include <stdexcept>

#include "emulators/stm32f4/elf_image.hpp"

namespace rig::board {

namespace ls = protocols::lockstep;
using emulators::stm32f4::kPsPerUs;
using emulators::stm32f4::RunState;

namespace {

// One power-on's share of the emulation figures.
void add_emulation(EmulationStats& sum, const emulators::stm32f4::Machine& m) {
  sum.instructions += m.instructions();
  sum.cycles += m.cycles();
  sum.sleep_cycles += m.sleep_cycles();
  sum.poll_skipped_cycles += m.poll_skipped_cycles();
  sum.simulated_ps += m.now_ps();
  sum.core_hz = m.core_hz();
  sum.stack_high_water_bytes = std::max(sum.stack_high_water_bytes, m.stack_high_water_bytes());
  sum.stack_bytes = m.stack_bytes();
}


double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

}  // namespace

BoardEndpoint::BoardEndpoint(BoardEndpointConfig config) : config_(std::move(config)) {
  try {
    image_ = emulators::stm32f4::read_elf(config_.image_path);
  } catch (const std::exception& e) {
    throw std::runtime_error(config_.name + ": board image " + config_.image_path + ": " + e.what());
  }
  power_up();
  if (config_.own_thread) worker_ = std::make_unique<QuantumWorker>();
}

BoardEndpoint::BoardEndpoint(BoardEndpointConfig config, emulators::stm32f4::ElfImage image)
    : config_(std::move(config)), image_(std::move(image)) {
  power_up();
  if (config_.own_thread) worker_ = std::make_unique<QuantumWorker>();
}

void BoardEndpoint::require_idle(const char* what) const {
  if (running()) throw std::logic_error(config_.name + ": " + what + " while its quantum runs in its own thread");
}

void BoardEndpoint::power_up() {
  // A fresh emulator is the chip at power-on: core reset from the vector
  // table, RAM holding only what the image loads, every peripheral at its
  // reset values.
  machine_ = std::make_unique<emulators::stm32f4::Machine>(config_.machine);
  try {
    machine_->load(image_);
  } catch (const std::exception& e) {
    throw std::runtime_error(config_.name + ": board image " + config_.image_path + ": " + e.what());
  }
  for (int u = 1; u <= 6; ++u)
    machine_->usart(u).on_tx([this, u](const emulators::stm32f4::TxByte& b) {
      emulators::stm32f4::TxByte shifted = b;
      shifted.end_ps += origin_ps_;
      tx_[static_cast<size_t>(u - 1)].push_back(shifted);
    });
  machine_->tim1().on_output([this](const emulators::stm32f4::PwmOutput& o) {
    const uint64_t pulse_ps = o.driven ? o.high_ps : 0;
    const auto pulse_us = static_cast<uint16_t>(std::min<uint64_t>((pulse_ps + kPsPerUs / 2) / kPsPerUs, 0xFFFF));
    const auto time_us = (origin_ps_ + o.from_ps + kPsPerUs - 1) / kPsPerUs;  // never early
    pwm_.push_back(ls::PwmEvent{static_cast<uint8_t>(o.channel - 1), pulse_us, time_us});
  });
  machine_->on_semihost_output([this](emulators::stm32f4::semihost::Stream, std::string_view text) {
    semihost_text_.append(text);
    constexpr size_t kKeep = 8192;
    if (semihost_text_.size() > kKeep) semihost_text_.erase(0, semihost_text_.size() - kKeep);
  });
  for (size_t n = 0; n < i2c_.size(); ++n)
    if (i2c_[n]) machine_->i2c(static_cast<int>(n + 1)).attach(i2c_[n].get());
  spi_wiring_.connect(*machine_);
  can_far_side_.connect(machine_->can1());
  power_ = Power::on;
}

void BoardEndpoint::cut_devices(uint64_t at_ps) {
  // The chip's pins go to their reset state: an open I2C or SPI transaction
  // ends as released lines end it, and a frame on its way to the DCMI is
  // not captured.
  for (auto& bus : i2c_)
    if (bus) bus->power_lost(at_ps);
  spi_wiring_.power_lost(at_ps);
  if (camera_) frames_unreceived_ += camera_->drop_pending();
  const auto& dcmi = machine_->dcmi().stats();
  dcmi_before_.frames_sent += dcmi.frames_sent;
  dcmi_before_.frames_captured += dcmi.frames_captured;
  dcmi_before_.frames_missed += dcmi.frames_missed;
  add_emulation(emulation_before_, *machine_);
}

void BoardEndpoint::power_down() {
  cut_devices(origin_ps_ + machine_->now_ps());
  // What was on its way in is lost with the receiver; what the image had
  // put out by the last quantum's end was taken with that quantum's Done.
  rx_.clear();
  for (auto& t : tx_) t.clear();
  pwm_.clear();
  power_ = Power::off;
}

bool BoardEndpoint::system_reset(endpoint::QuantumResult& failure) {
  // Unlike a power loss this comes inside a quantum: what the image sent
  // before it stays for the quantum's Done, and bytes still on their way in
  // reach the reset chip (its USARTs drop them until they are set up again).
  const uint64_t at_ps = origin_ps_ + machine_->now_ps();
  cut_devices(at_ps);
  origin_ps_ = at_ps;
  try {
    power_up();
  } catch (const std::exception& e) {
    failure = {};
    failure.outcome = endpoint::Outcome::faulted;
    failure.message = config_.name + ": board image requested a system reset at " + std::to_string(at_ps / kPsPerUs) +
                      " us, and it could not be started again: " + e.what();
    return false;
  }
  ++system_resets_;
  return true;
}

void BoardEndpoint::attach_i2c(int bus, emulators::stm32f4::I2cBusDevices* devices) {
  if (bus < 1 || bus > 3) throw std::invalid_argument(config_.name + ": no I2C" + std::to_string(bus) + " on the STM32F407 (1..3)");
  auto& slot = i2c_[static_cast<size_t>(bus - 1)];
  slot = devices != nullptr ? std::make_unique<ShiftedI2c>(origin_ps_, devices) : nullptr;
  machine_->i2c(bus).attach(slot.get());
}

bool BoardEndpoint::ShiftedI2c::address(uint8_t addr7, bool read, uint64_t t_ps) {
  open_ = true;
  return devices_->address(addr7, read, t_ps + origin_ps_);
}

void BoardEndpoint::ShiftedI2c::stop(uint64_t t_ps) {
  open_ = false;
  devices_->stop(t_ps + origin_ps_);
}

void BoardEndpoint::ShiftedI2c::power_lost(uint64_t trial_ps) {
  // The pull-ups take SDA high while SCL is high: the devices see a STOP.
  if (open_) devices_->stop(trial_ps);
  open_ = false;
}

bool BoardEndpoint::alive() const { return power_ != Power::off && machine_->state() == RunState::running; }

bool BoardEndpoint::deliver_usart(uint8_t usart, const uint8_t* data, size_t n, endpoint::TimeUs first_us,
                                  uint32_t spacing_ns, std::string& error, uint8_t line_flags) {
  require_idle("bytes were delivered");
  if (usart < 1 || usart > 6) {
    error = config_.name + ": no USART" + std::to_string(usart) + " on the STM32F407 (1..6)";
    return false;
  }
  if (power_ != Power::on) return true;  // no receiver runs: the bytes are lost on the line
  for (size_t i = 0; i < n; ++i) {
    const uint64_t complete_ps = first_us * kPsPerUs + static_cast<uint64_t>(i) * spacing_ns * 1000u;
    rx_.push_back(RxByte{usart, data[i], complete_ps, line_flags});
  }
  return true;
}

bool BoardEndpoint::deliver_can(const protocols::CanFrame& frame, endpoint::TimeUs at_us, std::string& error) {
  require_idle("a CAN frame was delivered");
  if (power_ != Power::on) {
    error = config_.name + ": a CAN frame was delivered while the board is not powered";
    return false;
  }
  const uint64_t now_ps = machine_->now_ps();
  const uint64_t at_ps = at_us * kPsPerUs > origin_ps_ ? at_us * kPsPerUs - origin_ps_ : 0;
  machine_->can1().receive_at(to_wire_frame(frame), std::max(at_ps, now_ps));
  return true;
}

void BoardEndpoint::deliver_frame(const ls::FrameEvent& frame) {
  require_idle("a camera frame was delivered");
  // Without a feed the frame has nowhere to go: the next quantum fails with
  // that said, rather than the image missing frames.
  if (!camera_) {
    ++frames_ignored_;
    return;
  }
  if (power_ != Power::on) {  // nothing samples the pixel port
    ++frames_unreceived_;
    return;
  }
  std::string error;
  if (!camera_->take(frame, error) && camera_error_.empty()) camera_error_ = config_.name + ": " + error;
}

EmulationStats BoardEndpoint::emulation_stats() const {
  EmulationStats s = emulation_before_;
  if (power_ != Power::off) add_emulation(s, *machine_);
  return s;
}

emulators::stm32f4::DcmiStats BoardEndpoint::dcmi_stats() const {
  emulators::stm32f4::DcmiStats s = dcmi_before_;
  if (power_ != Power::off) {
    const auto& now = machine_->dcmi().stats();
    s.frames_sent += now.frames_sent;
    s.frames_captured += now.frames_captured;
    s.frames_missed += now.frames_missed;
  }
  return s;
}

bool BoardEndpoint::feed_frame(DcmiCameraFeed::Frame frame, endpoint::QuantumResult& failure) {
  // The size the image's DCMI driver armed DMA2 stream 1 for: a camera frame
  // of another size would overrun it or leave it waiting on the chip, which
  // is a wiring mistake of the rig, so it is named rather than emulated.
  const size_t words = (frame.bytes.size() + 3) / 4;
  auto& dma = machine_->dma2();
  if (dma.stream_enabled(1) && dma.ndtr(1) != words) {
    failure = {};
    failure.outcome = endpoint::Outcome::io_error;
    failure.message = config_.name + ": camera frame " + std::to_string(frame.sequence) + " (" + camera_->describe() +
                      ", " + std::to_string(words) + " words) does not fit the transfer the image armed on DMA2 " +
                      "stream 1 (NDTR " + std::to_string(dma.ndtr(1)) + " words): its DCMI driver expects another "
                      "frame size";
    return false;
  }
  machine_->dcmi().send_frame(std::move(frame.bytes), frame.readout_ps);
  return true;
}

bool BoardEndpoint::failed(endpoint::QuantumResult& failure) {
  failure = {};
  if (power_ == Power::off) {
    failure.outcome = endpoint::Outcome::crashed;
    failure.message = config_.name + ": board powered off at " + std::to_string(fault_ps_ / kPsPerUs) + " us";
    return true;
  }
  if (power_ == Power::stuck) {
    // Its CPU answers nothing from here on, and no wall clock can tell that
    // in-process: the first grant after the hang names it.
    failure.outcome = endpoint::Outcome::hung;
    failure.message = config_.name + ": board CPU stuck since " + std::to_string(fault_ps_ / kPsPerUs) +
                      " us (interrupts masked): no Done for the grant";
    return true;
  }
  switch (machine_->state()) {
    case RunState::running:
      return false;
    case RunState::exited:
      failure.outcome = endpoint::Outcome::exited;
      failure.exit_status = machine_->exit_status();
      failure.message = config_.name + ": board image exited with status " + std::to_string(machine_->exit_status());
      return true;
    case RunState::error:
      failure.outcome = endpoint::Outcome::faulted;
      failure.message = config_.name + ": board emulation stopped: " + machine_->error();
      return true;
    case RunState::reset_requested:  // run_to() carries it out; left only if that failed
      failure.outcome = endpoint::Outcome::faulted;
      failure.message = config_.name + ": board image requested a system reset that was not carried out";
      return true;
  }
  return false;
}

bool BoardEndpoint::run_to(uint64_t t_ps, endpoint::QuantumResult& failure) {
  while (t_ps > origin_ps_ + machine_->now_ps()) {
    const double cpu0 = thread_cpu_s();
    machine_->run_until_ps(t_ps - origin_ps_);
    cpu_s_ += thread_cpu_s() - cpu0;
    if (machine_->state() != RunState::reset_requested) break;
    if (!system_reset(failure)) return false;
  }
  return !failed(failure);
}

void BoardEndpoint::add_tx(uint8_t usart, const emulators::stm32f4::TxByte& b) {
  ls::Done& d = result_.done;
  const uint64_t time_us = b.end_ps / kPsPerUs;
  const uint32_t spacing_ns = static_cast<uint32_t>((machine_->usart(usart).frame_ps() + 500) / 1000);
  ls::ByteRun* last = d.n_tx_runs > 0 ? &d.tx_runs[d.n_tx_runs - 1] : nullptr;
  // A run goes on while its spacing gives each byte's time exactly.
  const bool continues = last != nullptr && last->usart == usart && last->count < 0xFFFF &&
                         last->spacing_ns == spacing_ns && ls::byte_time_us(*last, last->count) == time_us;
  if (continues) {
    ++last->count;
  } else if (d.n_tx_runs == ls::kMaxByteRuns) {
    d.flags |= ls::kDoneTxOverflow;
    return;
  } else {
    d.tx_runs[d.n_tx_runs++] = ls::ByteRun{usart, 1, spacing_ns, time_us};
  }
  result_.tx[usart - 1u].push_back(b.byte);
}

bool BoardEndpoint::begin_quantum(endpoint::TimeUs end_us, endpoint::QuantumResult& failure) {
  require_idle("a quantum was granted");
  if (!worker_) return run_quantum(end_us, failure);
  worker_ok_ = true;
  worker_->post([this, end_us] { worker_ok_ = run_quantum(end_us, worker_failure_); });
  return true;
}

void BoardEndpoint::collect_worker() {
  worker_->collect();  // rethrows what the quantum threw, as the synchronous endpoint would
  if (!worker_ok_) result_ = std::move(worker_failure_);
}

void BoardEndpoint::poll_fds(std::vector<pollfd>& out) const {
  if (running()) out.push_back(pollfd{worker_->fd(), POLLIN, 0});
}

void BoardEndpoint::service(const pollfd*) {
  if (running() && worker_->finished()) collect_worker();
}

void BoardEndpoint::on_deadline() {
  // The wall bound is the other endpoints' (reply_timeout_ms() is 0 here):
  // an emulated quantum always ends, so it is waited for.
  if (running()) collect_worker();
}

bool BoardEndpoint::run_quantum(endpoint::TimeUs end_us, endpoint::QuantumResult& failure) {
  if (frames_ignored_ > 0) {
    failure = {};
    failure.outcome = endpoint::Outcome::io_error;
    failure.message = config_.name + ": a camera frame was delivered, but no camera feed is attached to the "
                                     "image's DCMI (attach_camera)";
    return false;
  }
  if (!camera_error_.empty()) {
    failure = {};
    failure.outcome = endpoint::Outcome::io_error;
    failure.message = camera_error_;
    return false;
  }
  if (failed(failure)) return false;
  const uint64_t end_ps = end_us * kPsPerUs;
  // Each RX byte enters the line one frame time before its stop bit ends,
  // so that it lands in RDR at the time the link gave it; a byte whose start
  // lies before the present enters at once (late by that much, at most a
  // frame time). Camera frames start at their VSYNC times, in time order
  // with the bytes (a byte first at a tie).
  auto start_of = [&](const RxByte& b) {
    const uint64_t frame_ps = machine_->usart(b.usart).frame_ps();
    return b.complete_ps > origin_ps_ + frame_ps ? b.complete_ps - frame_ps : origin_ps_;
  };
  for (;;) {
    auto first = std::min_element(rx_.begin(), rx_.end(),
                                  [&](const RxByte& a, const RxByte& b) { return start_of(a) < start_of(b); });
    const uint64_t byte_ps = first != rx_.end() ? start_of(*first) : UINT64_MAX;
    const uint64_t frame_ps = camera_ && camera_->pending() ? camera_->next().start_ps : UINT64_MAX;
    if (std::min(byte_ps, frame_ps) > end_ps) break;
    if (frame_ps < byte_ps) {
      if (!run_to(frame_ps, failure)) return false;
      if (!feed_frame(camera_->pop(), failure)) return false;
      continue;
    }
    if (!run_to(byte_ps, failure)) return false;
    // Bytes of one USART leave in delivery order.
    auto same = std::find_if(rx_.begin(), rx_.end(), [&](const RxByte& b) { return b.usart == first->usart; });
    namespace sr = emulators::stm32f4::usart;
    const uint32_t sr_errors = ((same->line_flags & ls::kLineFramingError) ? sr::FE : 0u) |
                               ((same->line_flags & ls::kLineNoise) ? sr::NF : 0u) |
                               ((same->line_flags & ls::kLineParityError) ? sr::PE : 0u);
    machine_->usart(same->usart).receive(&same->value, 1, sr_errors);
    rx_.erase(same);
  }
  if (!run_to(end_ps, failure)) return false;

  result_ = {};
  result_.done.sequence = ++sequence_;
  result_.done.now_us = end_us;
  result_.done.can_tx[0] = can_far_side_.take_sent();
  for (uint8_t u = 1; u <= 6; ++u) {
    for (const auto& b : tx_[u - 1u]) add_tx(u, b);
    tx_[u - 1u].clear();
  }
  std::stable_sort(pwm_.begin(), pwm_.end(), [](const ls::PwmEvent& a, const ls::PwmEvent& b) { return a.time_us < b.time_us; });
  for (const auto& e : pwm_) {
    if (result_.done.n_pwm_events == ls::kMaxPwmEvents) {
      result_.done.flags |= ls::kDonePwmOverflow;
      break;
    }
    result_.done.pwm_events[result_.done.n_pwm_events++] = e;
  }
  pwm_.clear();
  return true;
}

bool BoardEndpoint::grant_ahead(endpoint::TimeUs, endpoint::QuantumResult& failure) {
  // Never granted ahead: the next begin_quantum runs the quantum in turn.
  failure = {};
  return true;
}

bool BoardEndpoint::collect_ahead(endpoint::TimeUs end_us, endpoint::QuantumResult& failure) {
  return begin_quantum(end_us, failure);
}

endpoint::QuantumResult BoardEndpoint::take_result() { return std::move(result_); }

endpoint::QuantumResult BoardEndpoint::shutdown() {
  if (running()) collect_worker();
  endpoint::QuantumResult r;
  r.outcome = endpoint::Outcome::exited;
  r.exit_status = machine_->state() == RunState::exited ? machine_->exit_status() : 0;
  r.message = config_.name + ": board emulation ended at " +
              std::to_string((origin_ps_ + machine_->now_ps()) / kPsPerUs) + " us";
  return r;
}

bool BoardEndpoint::crash(std::string& how, std::string& error) {
  require_idle("a crash was injected");
  error.clear();
  if (power_ == Power::off) {
    error = config_.name + " (board): already powered off";
    return false;
  }
  // A power loss rather than a locked-up core: a Cortex-M in lockup keeps
  // its timers running with the last compare values, and the scenario's
  // crash promises an FC whose PWM stops, as a killed host process's does.
  fault_ps_ = origin_ps_ + machine_->now_ps();
  how = "board power removed at " + std::to_string(fault_ps_ / kPsPerUs) + " us: the core stopped after " +
        std::to_string(machine_->instructions()) + " instructions, TIM1's outputs and the USARTs with it";
  power_down();
  return true;
}

bool BoardEndpoint::stop_answering(std::string& error) {
  require_idle("a hang was injected");
  error.clear();
  if (power_ != Power::on) {
    error = config_.name + " (board): not running, cannot hang";
    return false;
  }
  // The emulator is not run again: a CPU spinning with interrupts masked
  // sends nothing more, and TIM1 holding its last compare values is what
  // the rig's ESCs already hold from the last PWM events.
  fault_ps_ = origin_ps_ + machine_->now_ps();
  rx_.clear();
  if (camera_) frames_unreceived_ += camera_->drop_pending();
  power_ = Power::stuck;
  return true;
}

bool BoardEndpoint::restart(endpoint::TimeUs start_us, std::string& error) {
  require_idle("a restart was injected");
  error.clear();
  const uint64_t start_ps = start_us * kPsPerUs;
  if (power_ != Power::off) {
    if (start_ps < origin_ps_ + machine_->now_ps()) {
      error = config_.name + " (board): restart at " + std::to_string(start_us) + " us is before its present, " +
              std::to_string((origin_ps_ + machine_->now_ps()) / kPsPerUs) + " us";
      return false;
    }
    fault_ps_ = origin_ps_ + machine_->now_ps();
    power_down();
  } else if (start_ps < fault_ps_) {
    error = config_.name + " (board): restart at " + std::to_string(start_us) +
            " us is before it was powered off, at " + std::to_string(fault_ps_ / kPsPerUs) + " us";
    return false;
  }
  rx_.clear();
  origin_ps_ = start_ps;
  try {
    power_up();
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  sequence_ = 0;
  return true;
}

}  // namespace rig::board
