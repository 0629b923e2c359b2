#pragma once
// A firmware as the trial sees it: something that takes what is due in the
// next quantum (USART bytes with their times, camera frames), runs to the end
// of a granted quantum while its sensor-bus traffic is served, and reports
// what it put out (a lockstep Done). The host firmware process
// (rig/process) is one implementation; a board image in an MCU emulator and
// a real board on a device are others. Several endpoints run a quantum at
// once through Lockstep (lockstep.hpp), which waits on all of them: each
// endpoint says what to wait on (poll_fds, ring_ready) and does its share of
// the work when woken (service).
#include <poll.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "protocols/can_frame.hpp"
#include "protocols/lockstep.hpp"

namespace rig::endpoint {

using protocols::lockstep::TimeUs;

enum class Outcome : uint8_t {
  done = 0,        // the quantum completed
  hung,            // no Done within reply_timeout_ms
  crashed,         // ended by a signal
  exited,          // ended with an exit status
  faulted,         // the firmware reported a Fault (then exits 3)
  protocol_error,  // a message did not decode, or Done overflowed
  io_error,        // bytes or frames the Done names did not arrive
};
const char* to_string(Outcome o);

struct QuantumResult {
  Outcome outcome = Outcome::done;
  std::string message;                      // names the firmware and what happened
  protocols::lockstep::Done done{};         // valid when outcome == done
  std::array<std::vector<uint8_t>, 6> tx;   // bytes of done.tx_runs per USART (index usart-1)
  int exit_status = -1;                     // exited
  int signal = 0;                           // crashed
  bool ok() const { return outcome == Outcome::done; }
};

// What the rig answers to one frame from the firmware.
struct BusReplies {
  std::vector<protocols::CanFrame> frames;  // sent back on the same bus at once
  // When the reply is complete at the node, if later than the transaction's
  // own bus time (an injected delay): sent to the port as a BusReply first.
  // 0: no delay. protocols::lockstep::kBusReplyNever: this completes a
  // request that will never be answered (a silent device; frames empty).
  TimeUs due_us = 0;
};

// Serves one frame the firmware put on CAN `bus` (a sensor-bus request
// segment, or anything else it sent); now_us is the simulated start of the
// transaction (the last BusTime).
using BusHandler = std::function<void(uint8_t bus, TimeUs now_us, const protocols::CanFrame& in,
                                      BusReplies& replies)>;

class FirmwareEndpoint {
 public:
  virtual ~FirmwareEndpoint() = default;

  // In every message about this firmware.
  virtual const std::string& name() const = 0;
  // What runs the firmware, for the verdict: "host" (a host build as a
  // process), and later "board" (an image in an MCU emulator) or "device".
  virtual const char* kind() const = 0;
  virtual bool alive() const = 0;
  // CPU time the firmware used so far (user + system), seconds.
  virtual double cpu_s() const = 0;
  // What the firmware wrote to its error output (the last few KiB).
  virtual const std::string& stderr_text() = 0;

  virtual void set_bus_handler(BusHandler handler) = 0;
  // What is due in the next quantum: bytes on a USART (byte i complete at
  // first_us + i * spacing_ns / 1000; line_flags, protocols::lockstep::kLine*,
  // the receiver's line status for each of them), a camera frame.
  virtual bool deliver_usart(uint8_t usart, const uint8_t* data, size_t n, TimeUs first_us,
                             uint32_t spacing_ns, std::string& error, uint8_t line_flags = 0) = 0;
  virtual void deliver_frame(const protocols::lockstep::FrameEvent& frame) = 0;

  // One quantum in steps, so that several endpoints run it at once:
  // begin_quantum grants (previous end, end_us]; grant_ahead grants it before
  // its turn (collected by the next begin of that quantum through
  // collect_ahead); then, while waiting(), the Lockstep polls poll_fds()
  // (after ring_ready() found nothing without a system call, and with the
  // rings armed) and calls service(); on_deadline() when the wall bound
  // passes; take_result() when it stops waiting.
  virtual bool begin_quantum(TimeUs end_us, QuantumResult& failure) = 0;
  virtual bool grant_ahead(TimeUs end_us, QuantumResult& failure) = 0;
  virtual bool granted_ahead() const = 0;
  virtual bool collect_ahead(TimeUs end_us, QuantumResult& failure) = 0;
  virtual bool waiting() const = 0;
  virtual void poll_fds(std::vector<pollfd>& out) const = 0;
  virtual void service(const pollfd* fds) = 0;
  virtual bool ring_ready() const = 0;
  virtual bool ringed() const = 0;
  virtual void arm_rings(bool on) = 0;
  virtual void on_deadline() = 0;
  virtual QuantumResult take_result() = 0;
  virtual uint32_t reply_timeout_ms() const = 0;

  // Ends the firmware (bounded): outcome exited with its status, or
  // crashed/hung.
  virtual QuantumResult shutdown() = 0;

  // Process faults (scenario field `processes`), applied between quanta,
  // never while a grant is open. An endpoint that cannot do one says so
  // (false, `error`). crash: the firmware ends at once; `how` says how it
  // ended. stop_answering: it stops (SIGSTOP for a process): the next grant
  // goes unanswered and the hang detector names it. restart: ended if still
  // running, then started again with its clock at start_us (a reboot); it
  // answers Hello before this returns.
  virtual bool crash(std::string& how, std::string& error) {
    (void)how;
    error = name() + " (" + kind() + "): cannot be crashed by the rig";
    return false;
  }
  virtual bool stop_answering(std::string& error) {
    error = name() + " (" + kind() + "): cannot be made to hang by the rig";
    return false;
  }
  virtual bool restart(TimeUs start_us, std::string& error) {
    (void)start_us;
    error = name() + " (" + kind() + "): cannot be rebooted by the rig";
    return false;
  }
};

}  // namespace rig::endpoint
