#pragma once
// A CAN controller of the host port over a CanLink (SocketCAN or the
// rig-internal bus). In lockstep the frames a Grant names (can_rx_due) are
// read before the quantum and are readable from its start; every frame sent
// (by the firmware or by the sensor-bus master) is counted in Done.can_tx.
#include <deque>
#include <memory>

#include "hal/host/can_link.hpp"
#include "hal/can.hpp"
#include "quantum_participant.hpp"

namespace hal::host {

class HostCan final : public hal::CanBus, public QuantumParticipant {
 public:
  static constexpr size_t kRxFifoFrames = 64;

  HostCan(uint8_t bus, std::unique_ptr<CanLink> link, bool lockstep, uint32_t rx_timeout_ms);

  Status send(const CanFrame& frame) override;
  bool receive(CanFrame& out) override;
  CanStats stats() const override { return stats_; }

  bool on_grant(const protocols::lockstep::Grant& grant, std::string& error) override;
  void on_flush(TimeUs now_us, protocols::lockstep::Done* done) override;

  // For the sensor-bus master: wait (wall-bounded) for the next frame; frames
  // it does not want go back through keep_for_firmware().
  LinkRecv wait_frame(CanFrame& out, int timeout_ms);
  void keep_for_firmware(const CanFrame& f);
  int poll_fd() const { return link_->poll_fd(); }
  // The rig-internal bus: a sensor-bus transaction's frames go out as one
  // packet with its simulated start, and its response comes back as one
  // (can_link.hpp BusPacket). Sent frames count in Done.can_tx as ever.
  bool carries_packets() const { return link_->carries_packets(); }
  Status send_packet(const BusPacket& packet);
  LinkRecv wait_packet(BusPacket& out, int timeout_ms);

 private:
  uint8_t bus_;
  std::unique_ptr<CanLink> link_;
  bool lockstep_;
  uint32_t rx_timeout_ms_;
  std::deque<CanFrame> rx_;
  uint16_t tx_since_done_ = 0;
  CanStats stats_{};
};

}  // namespace hal::host
