#include "host_clock.hpp"

#include <unistd.h>

#include <cstdio>

#include "seqpacket_io.hpp"
#include "wall_clock.hpp"

namespace hal::host {

namespace ls = protocols::lockstep;

HostClock::HostClock(int lockstep_fd, double speed, uint16_t node_id, ChannelRings* rings, TimeUs start_us)
    : fd_(lockstep_fd), channel_(lockstep_fd, rings, false), speed_(speed), node_id_(node_id), wall_start_ns_(wall_now_ns()),
      now_us_(start_us), end_us_(start_us), packet_(ls::kMaxPacketBytes) {}

bool HostClock::running() const { return running_ && (lockstep() || !stop_requested()); }

TimeUs HostClock::now_us() const {
  if (lockstep()) return now_us_;
  const double wall_us = static_cast<double>(wall_now_ns() - wall_start_ns_) / 1000.0;
  return static_cast<TimeUs>(wall_us * speed_);
}

void HostClock::sleep_until_us(TimeUs t_us) {
  if (!lockstep()) {
    for (QuantumParticipant* p : participants_) p->on_flush(now_us(), nullptr);
    if (running() && t_us > now_us()) {
      const double wall_ns = static_cast<double>(t_us) * 1000.0 / speed_;
      wall_sleep_until_ns(wall_start_ns_ + static_cast<uint64_t>(wall_ns));
    }
    for (QuantumParticipant* p : participants_) p->on_poll(now_us());
    return;
  }
  while (running_ && t_us > end_us_) end_quantum();
  if (t_us > now_us_) now_us_ = t_us;
}

void HostClock::advance_us(TimeUs d_us) {
  if (lockstep()) now_us_ += d_us;
}

void HostClock::stamp_bus_request() {
  if (!lockstep() || !running_) return;
  uint8_t buf[ls::kHeaderBytes + ls::kBusTimeBodyBytes];
  const size_t n = ls::encode(ls::BusTime{now_us_}, buf, sizeof buf);
  if (!channel_.send(buf, n)) running_ = false;
}

bool HostClock::take_bus_reply(TimeUs& due_us) {
  if (!lockstep() || !running_) return false;
  const long n = channel_.peek(packet_.data(), packet_.size());
  if (n == 0) {
    running_ = false;  // the rig is gone
    return false;
  }
  ls::MessageType type{};
  if (n < 0 || !ls::peek_type(packet_.data(), static_cast<size_t>(n), type) ||
      type != ls::MessageType::bus_reply)
    return false;
  channel_.recv(packet_.data(), packet_.size(), 0);
  ls::BusReplyDue due;
  if (!ls::decode(packet_.data(), static_cast<size_t>(n), due).ok()) return false;
  due_us = due.due_us;
  return true;
}

bool HostClock::start() {
  if (!lockstep()) return true;
  uint8_t buf[ls::kMaxPacketBytes];
  const size_t n = ls::encode(ls::Hello{node_id_, static_cast<uint32_t>(getpid())}, buf, sizeof buf);
  if (!channel_.send(buf, n)) {
    running_ = false;
    return false;
  }
  return await_grant();
}

void HostClock::finish() {
  if (!lockstep() || !grant_open_) return;
  running_ = false;
  if (now_us_ < end_us_) now_us_ = end_us_;
  end_quantum();  // sends Done; the wait after it ends on Shutdown or close
}

void HostClock::end_quantum() {
  if (now_us_ < end_us_) now_us_ = end_us_;
  done_ = ls::Done{};
  done_.sequence = sequence_;
  done_.now_us = now_us_;
  for (QuantumParticipant* p : participants_) p->on_flush(now_us_, &done_);
  if (!running_) done_.flags |= ls::kDoneStopping;
  const size_t n = ls::encode(done_, packet_.data(), packet_.size());
  grant_open_ = false;
  if (n == 0 || !channel_.send(packet_.data(), n)) {
    running_ = false;
    return;
  }
  if (running_) await_grant();
}

bool HostClock::await_grant() {
  uint8_t* buf = packet_.data();
  const long n = channel_.recv(buf, packet_.size(), -1, &grant_spin_);
  if (n <= 0) {  // the rig closed the channel (or died): stop
    running_ = false;
    return false;
  }
  ls::MessageType type{};
  ls::peek_type(buf, static_cast<size_t>(n), type);
  if (type == ls::MessageType::shutdown) {
    running_ = false;
    return false;
  }
  const ls::DecodeResult r = ls::decode(buf, static_cast<size_t>(n), grant_);
  if (!r.ok()) {
    fault(ls::FaultCode::protocol, std::string("grant after #") + std::to_string(sequence_) +
                                       " does not decode: " + ls::to_string(r.error) +
                                       " at byte " + std::to_string(r.offset));
    return false;
  }
  if (grant_.sequence != sequence_ + 1 || grant_.end_us < end_us_) {
    fault(ls::FaultCode::out_of_order,
          "grant #" + std::to_string(grant_.sequence) + " (end " + std::to_string(grant_.end_us) +
              " us) after #" + std::to_string(sequence_) + " (end " + std::to_string(end_us_) +
              " us)");
    return false;
  }
  sequence_ = grant_.sequence;
  end_us_ = grant_.end_us;
  grant_open_ = true;
  std::string error;
  for (QuantumParticipant* p : participants_) {
    if (!p->on_grant(grant_, error)) {
      fault(ls::FaultCode::rx_timeout, "grant #" + std::to_string(sequence_) + ": " + error);
      return false;
    }
  }
  return true;
}

void HostClock::fault(ls::FaultCode code, const std::string& text) {
  faulted_ = true;
  fault_text_ = text;
  running_ = false;
  grant_open_ = false;
  std::fprintf(stderr, "host port (node %u): lockstep fault: %s\n", node_id_, text.c_str());
  uint8_t buf[ls::kMaxPacketBytes];
  const size_t n = ls::encode(ls::make_fault(code, text.c_str()), buf, sizeof buf);
  channel_.send(buf, n);
}

}  // namespace hal::host
