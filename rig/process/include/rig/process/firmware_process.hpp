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
#include "rig/endpoint/firmware_endpoint.hpp"
#include "rig/endpoint/lockstep.hpp"
#include "rig/lockstep/grant_ledger.hpp"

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

// The endpoint types, under the names this module has always used.
using rig::endpoint::BusHandler;
using rig::endpoint::BusReplies;
using rig::endpoint::Outcome;
using rig::endpoint::QuantumResult;
using rig::endpoint::to_string;

// The host build of a firmware as a process: one FirmwareEndpoint.
class FirmwareProcess final : public rig::endpoint::FirmwareEndpoint {
 public:
  static std::unique_ptr<FirmwareProcess> launch(const FirmwareSpec& spec, std::string& error);
  ~FirmwareProcess() override;
  FirmwareProcess(const FirmwareProcess&) = delete;
  FirmwareProcess& operator=(const FirmwareProcess&) = delete;

  const std::string& name() const override { return spec_.name; }
  const char* kind() const override { return "host"; }
  double cpu_s() const override;
  pid_t pid() const { return pid_; }
  bool alive() const override { return pid_ > 0; }
  // The PTY slave path given to the firmware for that USART ("" if none).
  std::string slave_path(uint8_t usart) const;
  void set_bus_handler(BusHandler handler) override { handler_ = std::move(handler); }
  const std::string& stderr_text() override;  // what the firmware wrote to stderr (last 4 KiB)

  // What is due in the next quantum. Bytes: byte i complete at
  // first_us + i * spacing_ns / 1000 (protocols::lockstep::byte_time_us).
  // They are written to the PTY master now, so keep what one grant carries
  // under the PTY's buffer (4 KiB); at most kMaxByteRuns runs, kMaxFrameEvents
  // frames and kMaxPinEvents edges per grant.
  bool deliver_usart(uint8_t usart, const uint8_t* data, size_t n, TimeUs first_us,
                     uint32_t spacing_ns, std::string& error, uint8_t line_flags = 0) override;
  bool deliver_can(uint8_t bus, const protocols::CanFrame& frame, std::string& error);
  void deliver_frame(const protocols::lockstep::FrameEvent& frame) override {
    if (pid_ > 0) frames_.push_back(frame);
  }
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
  bool grant_ahead(TimeUs end_us, QuantumResult& failure) override;
  bool granted_ahead() const override { return ledger_.state() == rig::lockstep::GrantLedger::State::granted_ahead; }
  // Sends Shutdown and waits (bounded) for the process to exit; outcome
  // exited with its status, or crashed/hung.
  QuantumResult shutdown() override;
  TimeUs granted_us() const { return ledger_.granted_to_us(); }

  // Process faults (FirmwareEndpoint): crash SIGKILLs the group and reaps
  // it; stop_answering SIGSTOPs it; restart kills it if it still runs and
  // starts the same spec again on fresh PTYs, sockets and rings, with
  // --start-us=start_us (its stderr capture goes on in the same file).
  // While it is not running, what is delivered to it is lost, as bytes
  // sent to a board without power are.
  bool crash(std::string& how, std::string& error) override;
  bool stop_answering(std::string& error) override;
  bool restart(TimeUs start_us, std::string& error) override;
  uint32_t launches() const { return launches_; }

  // The two halves of run_until, for Lockstep (several processes at once).
  bool begin_quantum(TimeUs end_us, QuantumResult& failure) override;
  // For a quantum granted ahead: false (failure says why) unless it is end_us.
  bool collect_ahead(TimeUs end_us, QuantumResult& failure) override;
  void poll_fds(std::vector<pollfd>& out) const override;
  // Handles what poll() reported on this process's fds (starting at fds),
  // and what is waiting in its rings (fds == nullptr: only that).
  void service(const pollfd* fds) override;
  // Rings (hal/host/channel.hpp): a message is waiting in one (no system
  // call); all channels ringed; the waiting flags around a blocking poll().
  bool ring_ready() const override;
  bool ringed() const override;
  void arm_rings(bool on) override;
  bool waiting() const override { return waiting_; }
  void on_deadline() override;
  QuantumResult take_result() override { return std::move(result_); }
  uint32_t reply_timeout_ms() const override { return spec_.reply_timeout_ms; }

 private:
  explicit FirmwareProcess(FirmwareSpec spec);
  bool start(std::string& error);
  void reap_group();
  bool grant(TimeUs end_us, bool ahead, QuantumResult& failure);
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
  rig::lockstep::GrantLedger ledger_;  // sequences, grant-ahead and Done checks
  TimeUs bus_now_us_ = 0;
  TimeUs start_us_ = 0;     // --start-us of the running process
  uint32_t launches_ = 0;
  bool waiting_ = false;
  bool have_done_ = false;
  QuantumResult result_;
  std::vector<uint8_t> packet_;
};

// Lockstep over endpoints of any kind (rig/endpoint/lockstep.hpp).
using rig::endpoint::Lockstep;

}  // namespace rig::process
