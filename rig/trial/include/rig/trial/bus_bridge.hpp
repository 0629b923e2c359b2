#pragma once
// Joins a firmware process's sensor bus (rig/process: frames in, replies out,
// during the firmware's quantum) to a sensor-bus server (rig/sensor_bus:
// frames in, responses to a FrameSink).
#include <vector>

#include "rig/process/firmware_process.hpp"
#include "rig/sensor_bus/frame_sink.hpp"
#include "rig/sensor_bus/sensor_bus_server.hpp"

namespace rig::trial {

class BusBridge final : public rig::sensor_bus::FrameSink {
 public:
  void attach(rig::sensor_bus::SensorBusServer& server) { server_ = &server; }
  rig::process::BusHandler handler() {
    return [this](uint8_t, protocols::lockstep::TimeUs now_us, const protocols::CanFrame& in,
                  rig::process::BusReplies& replies) {
      replies_ = &replies;
      now_us_ = now_us;
      server_->receive(in, now_us);
      replies_ = nullptr;
    };
  }
  // A response the server sends while it serves a request goes back with
  // it, due when the server says (a device fault may delay it). The rig
  // advances the server only inside requests, so a response sent outside one
  // cannot happen; were it to, it is counted, not lost silently.
  void send(const protocols::CanFrame& frame, rig::sensor_bus::TimeUs at_us) override {
    if (replies_ == nullptr) {
      ++late_responses_;
      return;
    }
    replies_->frames.push_back(frame);
    if (at_us > now_us_ && at_us > replies_->due_us) replies_->due_us = at_us;
  }
  // A silent device (a fault knob) will never answer: tell the port at once
  // instead of letting it wait out its wall-time bound.
  void no_response(uint8_t, uint8_t, rig::sensor_bus::TimeUs) override {
    if (replies_ != nullptr) replies_->due_us = protocols::lockstep::kBusReplyNever;
  }
  uint64_t late_responses() const { return late_responses_; }

 private:
  rig::sensor_bus::SensorBusServer* server_ = nullptr;
  rig::process::BusReplies* replies_ = nullptr;
  rig::sensor_bus::TimeUs now_us_ = 0;
  uint64_t late_responses_ = 0;
};

}  // namespace rig::trial
