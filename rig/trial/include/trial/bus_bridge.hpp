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
                  std::vector<protocols::CanFrame>& replies) {
      replies_ = &replies;
      server_->receive(in, now_us);
      replies_ = nullptr;
    };
  }
  // A response the server sends. The rig configures no response delays, so
  // every response is due during the request it answers and goes back at
  // once; one sent outside a request (a delayed one) is counted, not lost.
  void send(const protocols::CanFrame& frame, rig::sensor_bus::TimeUs) override {
    if (replies_ != nullptr)
      replies_->push_back(frame);
    else
      ++late_responses_;
  }
  uint64_t late_responses() const { return late_responses_; }

 private:
  rig::sensor_bus::SensorBusServer* server_ = nullptr;
  std::vector<protocols::CanFrame>* replies_ = nullptr;
  uint64_t late_responses_ = 0;
};

}  // namespace rig::trial
