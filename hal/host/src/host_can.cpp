#include "host_can.hpp"

namespace hal::host {

namespace ls = protocols::lockstep;

HostCan::HostCan(uint8_t bus, std::unique_ptr<CanLink> link, bool lockstep, uint32_t rx_timeout_ms)
    : bus_(bus), link_(std::move(link)), lockstep_(lockstep), rx_timeout_ms_(rx_timeout_ms) {}

Status HostCan::send(const CanFrame& frame) {
  if (!protocols::is_valid(frame)) return Status::bad_arg;
  if (!link_->send(frame)) {
    ++stats_.bus_errors;
    return Status::error;
  }
  ++stats_.tx_frames;
  ++tx_since_done_;
  return Status::ok;
}

Status HostCan::send_packet(const BusPacket& packet) {
  for (size_t i = 0; i < packet.count; ++i)
    if (!protocols::is_valid(packet.frames[i])) return Status::bad_arg;
  if (!link_->send_packet(packet)) {
    ++stats_.bus_errors;
    return Status::error;
  }
  stats_.tx_frames += packet.count;
  tx_since_done_ = static_cast<uint16_t>(tx_since_done_ + packet.count);
  return Status::ok;
}

LinkRecv HostCan::wait_packet(BusPacket& out, int timeout_ms) {
  const LinkRecv r = link_->receive_packet(out, timeout_ms);
  if (r == LinkRecv::rejected) ++stats_.bus_errors;
  return r;
}

void HostCan::keep_for_firmware(const CanFrame& f) {
  if (rx_.size() >= kRxFifoFrames) {
    ++stats_.rx_overruns;
    return;
  }
  rx_.push_back(f);
}

bool HostCan::receive(CanFrame& out) {
  if (!lockstep_) {
    CanFrame f;
    LinkRecv r;
    while ((r = link_->receive(f, 0)) != LinkRecv::timeout && r != LinkRecv::closed) {
      if (r == LinkRecv::frame) keep_for_firmware(f);
      else ++stats_.bus_errors;
    }
  }
  if (rx_.empty()) return false;
  out = rx_.front();
  rx_.pop_front();
  ++stats_.rx_frames;
  return true;
}

LinkRecv HostCan::wait_frame(CanFrame& out, int timeout_ms) {
  const LinkRecv r = link_->receive(out, timeout_ms);
  if (r == LinkRecv::rejected) ++stats_.bus_errors;
  return r;
}

bool HostCan::on_grant(const ls::Grant& grant, std::string& error) {
  const uint16_t due = grant.can_rx_due[bus_ - 1];
  for (uint16_t i = 0; i < due; ++i) {
    CanFrame f;
    const LinkRecv r = link_->receive(f, static_cast<int>(rx_timeout_ms_));
    if (r == LinkRecv::frame) {
      keep_for_firmware(f);
      continue;
    }
    if (r == LinkRecv::rejected) {
      ++stats_.bus_errors;
      continue;  // a malformed frame still counts as one of those due
    }
    error = "can" + std::to_string(bus_) + ": " + std::to_string(due) + " frames due, " +
            std::to_string(i) + " arrived (" + (r == LinkRecv::timeout ? "timeout" : "bus closed") + ")";
    return false;
  }
  return true;
}

void HostCan::on_flush(TimeUs now_us, ls::Done* done) {
  (void)now_us;
  if (done == nullptr) return;
  done->can_tx[bus_ - 1] = tx_since_done_;
  tx_since_done_ = 0;
}

}  // namespace hal::host
