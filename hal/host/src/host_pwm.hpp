#pragma once
// The ESC timer of the host port: pulse widths are latched, and every change
// is listed in Done with its simulated time (the rig's motor models read them).
#include <array>
#include <vector>

#include "hal/can.hpp"
#include "hal/pwm.hpp"
#include "protocols/sensor_bus.hpp"
#include "quantum_participant.hpp"

namespace hal::host {

class HostPwm final : public hal::PwmOut, public QuantumParticipant {
 public:
  static constexpr uint8_t kChannels = 8;

  explicit HostPwm(const hal::Clock& clock) : clock_(clock) {}
  // Free-running (--pwm=canM): channels 0..3 also go out as a motor report
  // (protocols/sensor_bus.hpp) on `can`, the only way they reach the rig
  // without a Done: after the last of them is written, when any changed
  // since the last report (as the HIL image reports; a report mid-update
  // would pair this cycle's first widths with the last cycle's others). A
  // report the bus refuses is counted, and the next complete write sends
  // the widths again.
  void send_changes_on(hal::CanBus* can, uint8_t node) {
    can_ = can;
    node_ = node;
  }
  uint32_t frames_refused() const { return frames_refused_; }

  Status configure(uint32_t frame_rate_hz) override {
    if (frame_rate_hz == 0 || frame_rate_hz > 50000) return Status::bad_arg;
    frame_rate_hz_ = frame_rate_hz;
    return Status::ok;
  }
  uint8_t channels() const override { return kChannels; }
  void set_pulse_us(uint8_t channel, uint16_t pulse_us) override {
    if (channel >= kChannels) return;
    const bool changed = pulse_[channel] != pulse_us;
    pulse_[channel] = pulse_us;
    if (can_ == nullptr) {
      if (changed) changes_.push_back({channel, pulse_us, clock_.now_us()});
      return;
    }
    if (channel < protocols::kMotorReportChannels) unreported_ = unreported_ || changed;
    if (channel + 1u == protocols::kMotorReportChannels && unreported_) send_report();
  }
  uint16_t pulse_us(uint8_t channel) const override {
    return channel < kChannels ? pulse_[channel] : 0;
  }

  bool on_grant(const protocols::lockstep::Grant&, std::string&) override { return true; }
  void on_flush(TimeUs, protocols::lockstep::Done* done) override {
    if (done != nullptr) {
      for (const auto& c : changes_) {
        if (done->n_pwm_events == protocols::lockstep::kMaxPwmEvents) {
          done->flags |= protocols::lockstep::kDonePwmOverflow;
          break;
        }
        done->pwm_events[done->n_pwm_events++] = c;
      }
    }
    changes_.clear();
  }

 private:
  void send_report() {
    protocols::MotorReport r;
    r.node = node_;
    r.sequence = report_sequence_;
    for (size_t i = 0; i < protocols::kMotorReportChannels; ++i) r.pulse_us[i] = pulse_[i];
    if (can_->send(protocols::encode_motor_report(r)) != Status::ok) {
      ++frames_refused_;
      return;
    }
    ++report_sequence_;
    unreported_ = false;
  }

  const hal::Clock& clock_;
  uint32_t frame_rate_hz_ = 0;
  hal::CanBus* can_ = nullptr;
  uint8_t node_ = 0;
  uint32_t frames_refused_ = 0;
  uint8_t report_sequence_ = 0;  // wraps at 256, as the report's QQ byte
  bool unreported_ = false;      // channels 0..3 changed since the last report sent
  std::array<uint16_t, kChannels> pulse_{};
  std::vector<protocols::lockstep::PwmEvent> changes_;
};

}  // namespace hal::host
