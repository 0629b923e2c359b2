#pragma once
// The far side of the emulated STM32's bxCAN1 in a lockstep trial: the rig's
// node on the sensor bus. Each frame the controller finishes sending from a
// TX mailbox goes to the endpoint's BusHandler (the rig's sensor-bus server,
// rig/trial/bus_bridge.hpp) at the trial time its last bit ends, and is
// acknowledged; the response frames the handler returns go onto the bus at
// once (the server answers at the request's bus time) or, when the handler
// says they are due later (an injected delay), from that time on; bxCAN
// receives them into its FIFO with their interrupts as from any other node.
// A reply the handler marks as never coming sends nothing: the image's
// master times out by its own clock. Without a handler nothing acknowledges
// (the controller counts ACK errors, as on a bus with no other node).
//
// Times: the emulator counts from the board's power-on, the handler from the
// trial's start; origin_ps (the endpoint's power-on time) joins them.
#include <cstdint>

#include "emulators/stm32f4/bxcan.hpp"
#include "rig/endpoint/firmware_endpoint.hpp"

namespace rig::board {

struct BxCanFarSideStats {
  uint64_t frames_to_rig = 0;    // frames the image sent, acknowledged and handed to the handler
  uint64_t frames_from_rig = 0;  // response frames put on the bus for the image
  uint64_t delayed_replies = 0;  // replies the handler said were due later than the request's bus time
  uint64_t never_answered = 0;   // requests the handler said get no reply
};

class BxCanFarSide {
 public:
  // handler and origin_ps are the endpoint's and must outlive the far side.
  BxCanFarSide(const endpoint::BusHandler& handler, const uint64_t& origin_ps)
      : handler_(handler), origin_ps_(origin_ps) {}
  // Connects to can (a fresh emulator's CAN1, after every power-up).
  void connect(emulators::stm32f4::BxCan& can);
  // Frames sent since the last call (the Done's can_tx for CAN1).
  uint16_t take_sent();
  const BxCanFarSideStats& stats() const { return stats_; }

 private:
  bool on_frame(emulators::stm32f4::BxCan& can, const emulators::stm32f4::CanWireFrame& f, uint64_t end_ps);

  const endpoint::BusHandler& handler_;
  const uint64_t& origin_ps_;
  uint32_t sent_since_take_ = 0;
  BxCanFarSideStats stats_{};
};

protocols::CanFrame to_can_frame(const emulators::stm32f4::CanWireFrame& f);
emulators::stm32f4::CanWireFrame to_wire_frame(const protocols::CanFrame& f);

}  // namespace rig::board
