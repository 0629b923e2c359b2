#include "rig/board/bxcan_far_side.hpp"

#include <algorithm>

#include "emulators/stm32f4/sim_clock.hpp"

namespace rig::board {

using emulators::stm32f4::kPsPerUs;

protocols::CanFrame to_can_frame(const emulators::stm32f4::CanWireFrame& f) {
  protocols::CanFrame c;
  c.id = f.id;
  c.extended = f.extended;
  c.remote = f.remote;
  c.dlc = std::min<uint8_t>(f.dlc, 8);  // a DLC of 9..15 still carries 8 bytes
  for (size_t i = 0; i < 8; ++i) c.data[i] = f.data[i];
  return c;
}

emulators::stm32f4::CanWireFrame to_wire_frame(const protocols::CanFrame& f) {
  emulators::stm32f4::CanWireFrame w;
  w.id = f.id;
  w.extended = f.extended;
  w.remote = f.remote;
  w.dlc = f.dlc;
  for (size_t i = 0; i < 8; ++i) w.data[i] = f.data[i];
  return w;
}

void BxCanFarSide::connect(emulators::stm32f4::BxCan& can) {
  can.connect([this, &can](const emulators::stm32f4::CanWireFrame& f, uint64_t end_ps) {
    return on_frame(can, f, end_ps);
  });
}

bool BxCanFarSide::on_frame(emulators::stm32f4::BxCan& can, const emulators::stm32f4::CanWireFrame& f,
                            uint64_t end_ps) {
  if (!handler_) return false;  // no node on the bus to acknowledge it
  const uint64_t trial_ps = origin_ps_ + end_ps;
  const endpoint::TimeUs now_us = trial_ps / kPsPerUs;
  endpoint::BusReplies replies;
  handler_(1, now_us, to_can_frame(f), replies);
  ++stats_.frames_to_rig;
  ++sent_since_take_;
  if (replies.due_us == protocols::lockstep::kBusReplyNever) {
    ++stats_.never_answered;
    return true;
  }
  // The server answers at the request's bus time: the frames follow the
  // request's last frame on the bus; a later due time holds them back.
  uint64_t at_ps = end_ps;
  if (replies.due_us > now_us) {
    ++stats_.delayed_replies;
    at_ps = replies.due_us * kPsPerUs - origin_ps_;
  }
  for (const protocols::CanFrame& r : replies.frames) {
    can.receive_at(to_wire_frame(r), at_ps);
    ++stats_.frames_from_rig;
  }
  return true;
}

uint16_t BxCanFarSide::take_sent() {
  const auto n = static_cast<uint16_t>(std::min<uint32_t>(sent_since_take_, 0xFFFF));
  sent_since_take_ = 0;
  return n;
}

}  // namespace rig::board
