#pragma once
// The ESC timer of the host port: pulse widths are latched, and every change
// is listed in Done with its simulated time (the rig's motor models read them).
#include <array>
#include <vector>

#include "hal/can.hpp"
#include "hal/pwm.hpp"
#include "protocols/motor_output.hpp"
#include "quantum_participant.hpp"

namespace hal::host {

class HostPwm final : public hal::PwmOut, public QuantumParticipant {
 public:
  static constexpr uint8_t kChannels = 8;

  explicit HostPwm(const hal::Clock& clock) : clock_(clock) {}
  // Free-running (--pwm=canM): each change also goes out at once as a
  // motor-output frame on `can`, the only way it reaches the rig without a
  // Done. A frame the bus refuses is counted, not retried: the next change
  // of that channel carries the whole pulse width again.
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
    if (pulse_[channel] != pulse_us) {
      if (can_ != nullptr) {
        const protocols::MotorOutput m{node_, channel, pulse_us, static_cast<uint32_t>(clock_.now_us() / 1000)};
        if (can_->send(protocols::encode_motor_output(m)) != Status::ok) ++frames_refused_;
      } else {
        changes_.push_back({channel, pulse_us, clock_.now_us()});
      }
    }
    pulse_[channel] = pulse_us;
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
  const hal::Clock& clock_;
  uint32_t frame_rate_hz_ = 0;
  hal::CanBus* can_ = nullptr;
  uint8_t node_ = 0;
  uint32_t frames_refused_ = 0;
  std::array<uint16_t, kChannels> pulse_{};
  std::vector<protocols::lockstep::PwmEvent> changes_;
};

}  // namespace hal::host
