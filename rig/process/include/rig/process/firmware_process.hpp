#pragma once
// One host firmware process under the rig's control (docs/lockstep.md): the
// rig creates its PTY pairs (keeping the masters), its lockstep socketpair,
// its rig-internal CAN bus sockets (or names a SocketCAN interface), and
// starts it in its own process group. Each quantum: the caller delivers
// what is due (USART bytes with their times, CAN frames, camera frames, pin
// edges), then run_until(end_us) grants the quantum and waits, bounded in
// wall time, for Done while serving the sensor bus through the BusHandler.
// A hang (no Done in time), a crash (signal), an exit (status) or a Fault is
// reported with the firmware's name; the process group is killed on
// destruction and when the rig gets SIGINT/SIGTERM (child_guard.hpp).
#include <poll.h>
#include <sys/types.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hal/host/channel.hpp"
#include "hal/host/spin_policy.hpp"
#include "protocols/can_frame.hpp"
#include "protocols/lockstep.hpp"

namespace hal::host {
class CanLink;
}

namespace rig::process {

using protocols::lockstep::TimeUs;
class PtyPair;

struct UsartSpec {
  uint8_t usart = 1;     // 1..6
  uint32_t baud = 115200;
};

// On a SocketCAN interface several nodes share the bus: the sensor bus
// (requests/responses, told apart by node id) works for all of them, but
// deliver_can() frames reach every node, so use it only on the rig-internal
// bus (or with one node on the interface).
struct CanSpec {
  uint8_t bus = 1;                  // 1..2
  std::string socketcan_interface;  // empty: the rig-internal bus
};

struct FirmwareSpec {
  std::string name;          // in every message about this process
  std::string executable;
  std::vector<UsartSpec> usarts;
  std::vector<CanSpec> cans;
  std::string camera_shm;    // CameraWriter::name(), or empty
  uint16_t node_id = 0;
  uint64_t seed = 0;
  std::vector<std::string> extra_args;  // e.g. --i2c1=can1, --i2c-hz=400000
  uint32_t reply_timeout_ms = 5000;     // wall bound on Hello and on each Done
};

enum class Outcome : uint8_t {
  done = 0,        // the quantum completed
  hung,            // no Done within reply_timeout_ms
  crashed,         // ended by a signal
  exited,          // ended with an exit status
  faulted,         // the port sent a Fault (then exits 3)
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

class FirmwareProcess {
 public:
  static std::unique_ptr<FirmwareProcess> launch(const FirmwareSpec& spec, std::string& error);
  ~FirmwareProcess();
  FirmwareProcess(const FirmwareProcess&) = delete;
  FirmwareProcess& operator=(const FirmwareProcess&) = delete;

  const std::string& name() const { return spec_.name; }
  pid_t pid() const { return pid_; }
  bool alive() const { return pid_ > 0; }
  // The PTY slave path given to the firmware for that USART ("" if none).
  std::string slave_path(uint8_t usart) const;
  void set_bus_handler(BusHandler handler) { handler_ = std::move(handler); }
  const std::string& stderr_text();  // what the firmware wrote to stderr (last 4 KiB)

  // What is due in the next quantum. Bytes: byte i complete at
  // first_us + i * spacing_ns / 1000 (protocols::lockstep::byte_time_us).
  // They are written to the PTY master now, so keep what one grant carries
  // under the PTY's buffer (4 KiB); at most kMaxByteRuns runs, kMaxFrameEvents
  // frames and kMaxPinEvents edges per grant.
  bool deliver_usart(uint8_t usart, const uint8_t* data, size_t n, TimeUs first_us,
                     uint32_t spacing_ns, std::string& error);
  bool deliver_can(uint8_t bus, const protocols::CanFrame& frame, std::string& error);
  void deliver_frame(const protocols::lockstep::FrameEvent& frame) { frames_.push_back(frame); }
  void deliver_pin(const protocols::lockstep::PinEvent& edge) { pins_.push_back(edge); }
  // Bytes on that USART's PTY master beyond what Dones have named (should
  // be 0: anything else is an echo or a stray write).
  size_t unclaimed_usart_bytes(uint8_t usart) const;
  // Closes that USART's PTY master (the firmware sees a hang-up).
  void hang_up(uint8_t usart);

  // Grants (previous end, end_us] with everything delivered since the last
  // grant, and waits for Done.
  QuantumResult run_until(TimeUs end_us);
  // Grants (previous end, end_us] now, with what was delivered so far, and
  // returns at once: the next run_until(end_us), or a Lockstep's, collects
  // its Done instead of granting again. For a process that needs nothing
  // more for that quantum, so that it runs while the rig does other work.
  bool grant_ahead(TimeUs end_us, QuantumResult& failure);
  bool granted_ahead() const { return ahead_; }
  // Sends Shutdown and waits (bounded) for the process to exit; outcome
  // exited with its status, or crashed/hung.
  QuantumResult shutdown();
  TimeUs granted_us() const { return end_us_; }

  // The two halves of run_until, for Lockstep (several processes at once).
  bool begin_quantum(TimeUs end_us, QuantumResult& failure);
  // For a quantum granted ahead: false (failure says why) unless it is end_us.
  bool collect_ahead(TimeUs end_us, QuantumResult& failure);
  void poll_fds(std::vector<pollfd>& out) const;
  // Handles what poll() reported on this process's fds (starting at fds),
  // and what is waiting in its rings (fds == nullptr: only that).
  void service(const pollfd* fds);
  // Rings (hal/host/channel.hpp): a message is waiting in one (no system
  // call); all channels ringed; the waiting flags around a blocking poll().
  bool ring_ready() const;
  bool ringed() const;
  void arm_rings(bool on);
  bool waiting() const { return waiting_; }
  void on_deadline();
  QuantumResult take_result() { return std::move(result_); }
  uint32_t reply_timeout_ms() const { return spec_.reply_timeout_ms; }

 private:
  explicit FirmwareProcess(FirmwareSpec spec);
  bool start(std::string& error);
  bool handle_lockstep_packet();
  void serve_bus(size_t index);
  struct Bus;
  void serve_packet(Bus& b);
  void finish_done();
  void ended(const std::string& during);
  void fail(Outcome o, const std::string& what);
  std::string who() const;

  FirmwareSpec spec_;
  pid_t pid_ = -1;
  int lockstep_fd_ = -1;
  hal::host::RingArea* rings_ = nullptr;         // shared with the firmware; nullptr: plain packets
  std::unique_ptr<hal::host::Channel> lockstep_;  // on lockstep_fd_
  int stderr_fd_ = -1;
  std::string stderr_text_;
  std::array<std::unique_ptr<PtyPair>, 6> ptys_;
  struct Bus {
    uint8_t number = 0;
    std::unique_ptr<hal::host::CanLink> link;
    uint16_t pending_due = 0;     // frames delivered for the next grant
    uint16_t received = 0;        // frames from the firmware this quantum
    bool shared = false;          // a SocketCAN interface other nodes also use
  };
  std::vector<Bus> buses_;
  BusHandler handler_;
  BusReplies replies_;  // reused for every frame served (no allocation per request)
  std::vector<protocols::lockstep::ByteRun> runs_;
  std::vector<protocols::lockstep::FrameEvent> frames_;
  std::vector<protocols::lockstep::PinEvent> pins_;
  uint32_t sequence_ = 0;
  TimeUs end_us_ = 0;
  TimeUs bus_now_us_ = 0;
  bool waiting_ = false;
  bool have_done_ = false;
  bool ahead_ = false;  // granted by grant_ahead(), not yet collected
  QuantumResult result_;
  std::vector<uint8_t> packet_;
};

// Grants several processes the same quantum concurrently (each runs on its
// own core while the rig serves all their buses) and waits for all Dones.
class Lockstep {
 public:
  void add(FirmwareProcess& p) { processes_.push_back(&p); }
  // One result per process, in the order added.
  std::vector<QuantumResult> run_until(TimeUs end_us);

 private:
  std::vector<FirmwareProcess*> processes_;
  hal::host::SpinPolicy spin_;  // the waits for the firmwares' next message
  std::vector<pollfd> fds_;     // kept between quanta: no allocation per wait
  std::vector<size_t> first_;
};

}  // namespace rig::process
