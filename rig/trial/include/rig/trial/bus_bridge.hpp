#pragma once
// Joins a firmware process's sensor bus (rig/process: frames in, replies out,
// during the firmware's quantum) to a sensor-bus server (rig/sensor_bus:
// frames in, responses to a FrameSink). The frames cross here, so the
// scenario's sensor-bus faults (bus_fault_injector.hpp) strike here.
#include <vector>

#include "rig/process/firmware_process.hpp"
#include "rig/sensor_bus/frame_sink.hpp"
#include "rig/sensor_bus/sensor_bus_server.hpp"
#include "rig/trial/bus_fault_injector.hpp"

namespace rig::trial {

class BusBridge final : public rig::sensor_bus::FrameSink {
 public:
  void attach(rig::sensor_bus::SensorBusServer& server) { server_ = &server; }
  // Not owned; nullptr: a clean bus.
  void set_faults(BusFaultInjector* faults) { faults_ = faults; }
  rig::process::BusHandler handler() {
    return [this](uint8_t, protocols::lockstep::TimeUs now_us, const protocols::CanFrame& in,
                  rig::process::BusReplies& replies) {
      replies_ = &replies;
      now_us_ = now_us;
      rig::sensor_bus::TimeUs at_us = now_us;
      if (faults_ != nullptr) {
        // Frames on CAN go one after another: a frame made late (a
        // retransmission, a babbler ahead of it) makes the rest of its
        // transaction late too.
        protocols::SensorCanId id;
        if (protocols::parse_sensor_can_id(in, id) && id.segment == 0) late_us_ = 0;
        lost_ = false;
        const BusFaultInjector::Fate fate = faults_->request_frame(in, now_us + late_us_);
        if (fate.lost) {
          replies.due_us = protocols::lockstep::kBusReplyNever;  // the master times out
          replies_ = nullptr;
          return;
        }
        late_us_ += fate.delay_us;
        at_us = now_us + late_us_;
      }
      server_->receive(in, at_us);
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
    if (faults_ != nullptr) {
      if (lost_) return;  // the master stopped listening at the lost frame
      if (at_us < now_us_ + late_us_) at_us = now_us_ + late_us_;
      const BusFaultInjector::Fate fate = faults_->response_frame(frame, at_us);
      if (fate.lost) {
        lost_ = true;
        replies_->frames.clear();
        replies_->due_us = protocols::lockstep::kBusReplyNever;
        return;
      }
      late_us_ = at_us + fate.delay_us - now_us_;
      at_us += fate.delay_us;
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
  BusFaultInjector* faults_ = nullptr;
  rig::process::BusReplies* replies_ = nullptr;
  rig::sensor_bus::TimeUs now_us_ = 0;
  rig::sensor_bus::TimeUs late_us_ = 0;  // how late the transaction's frames are, by faults
  bool lost_ = false;
  uint64_t late_responses_ = 0;
};

}  // namespace rig::trial
