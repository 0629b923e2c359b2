#pragma once
// The host port's clock and scheduler. In lockstep it owns the quantum: time
// moves in sleep_until_us() and advance_us() only, and crossing the granted
// end sends Done and waits for the next Grant. In free-running mode it
// follows CLOCK_MONOTONIC times the speed factor.
#include <cstdint>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "hal/host/channel.hpp"
#include "hal/host/spin_policy.hpp"
#include "protocols/lockstep.hpp"
#include "quantum_participant.hpp"

namespace hal::host {

class HostClock final : public hal::Clock {
 public:
  // lockstep_fd < 0: free-running. rings: the lockstep channel's rings
  // (--rings-fd), or nullptr for plain packets. start_us: where lockstep
  // time starts (--start-us; the first grant must end after it).
  HostClock(int lockstep_fd, double speed, uint16_t node_id, ChannelRings* rings = nullptr, TimeUs start_us = 0);

  void add_participant(QuantumParticipant& p) { participants_.push_back(&p); }

  TimeUs now_us() const override;
  void sleep_until_us(TimeUs t_us) override;

  // A blocking transaction took d_us of simulated time (lockstep only; in
  // free-running mode the wall clock has moved by itself).
  void advance_us(TimeUs d_us);
  bool lockstep() const { return fd_ >= 0; }
  // Free-running: also false once SIGTERM/SIGINT asked it to stop (wall_clock.hpp).
  bool running() const;
  // Sends BusTime{now} ahead of a sensor-bus request (lockstep only).
  void stamp_bus_request();
  // Takes a BusReply the rig sent for the request in flight, if one is
  // waiting; never blocks and never takes any other message.
  bool take_bus_reply(TimeUs& due_us);
  int channel_fd() const { return fd_; }

  // Lockstep start: Hello, then the first Grant. False if the rig shut down
  // or closed the channel first (then the process has nothing to do).
  bool start();
  // The firmware returned: close an open grant with a Done (kDoneStopping).
  void finish();
  // Set when a Fault was sent; the process exits with status 3.
  bool faulted() const { return faulted_; }
  const std::string& fault_text() const { return fault_text_; }

 private:
  void end_quantum();
  bool await_grant();
  void fault(protocols::lockstep::FaultCode code, const std::string& text);

  int fd_;
  Channel channel_;
  double speed_;
  uint16_t node_id_;
  uint64_t wall_start_ns_ = 0;
  TimeUs now_us_ = 0;
  TimeUs end_us_ = 0;
  uint32_t sequence_ = 0;
  bool grant_open_ = false;
  bool running_ = true;
  bool faulted_ = false;
  std::string fault_text_;
  std::vector<QuantumParticipant*> participants_;
  protocols::lockstep::Grant grant_{};
  protocols::lockstep::Done done_{};
  std::vector<uint8_t> packet_;  // one receive/send buffer of kMaxPacketBytes
  SpinPolicy grant_spin_;        // the wait for the next Grant
};

}  // namespace hal::host
