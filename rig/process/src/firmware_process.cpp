#include "rig/process/firmware_process.hpp"

#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <new>

#include "hal/host/can_link.hpp"
#include "protocols/sensor_bus.hpp"
#include "rig/endpoint/lockstep.hpp"
#include "rig/process/child_guard.hpp"
#include "rig/process/process_cpu.hpp"
#include "rig/process/pty_pair.hpp"
#include "spawn.hpp"
#include "usart_ptys.hpp"

namespace rig::process {

namespace ls = protocols::lockstep;

namespace {

constexpr int kLockstepChildFd = 10;
constexpr int kFirstBusChildFd = 11;
constexpr int kRingsChildFd = 9;
constexpr size_t kStderrKeepBytes = 4096;

uint64_t now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000u + static_cast<uint64_t>(ts.tv_nsec) / 1000000u;
}

}  // namespace

FirmwareProcess::FirmwareProcess(FirmwareSpec spec)
    : spec_(std::move(spec)), packet_(ls::kMaxPacketBytes) {}

FirmwareProcess::~FirmwareProcess() {
  if (pid_ > 0) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    unregister_child_group(pid_);
  }
  if (lockstep_fd_ >= 0) close(lockstep_fd_);
  if (rings_ != nullptr) munmap(rings_, sizeof(hal::host::RingArea));
  if (stderr_fd_ >= 0) close(stderr_fd_);
}

std::string FirmwareProcess::who() const {
  // The role, and the file when it is not the usual one (--firmware /bin/true).
  const std::string file = spec_.executable.substr(spec_.executable.rfind('/') + 1);
  return "firmware '" + spec_.name + "' (" + (file == spec_.name ? "" : spec_.executable + ", ") + "pid " +
         std::to_string(pid_) + ")";
}

std::string FirmwareProcess::slave_path(uint8_t usart) const {
  if (usart < 1 || usart > 6 || !ptys_[usart - 1]) return "";
  return ptys_[usart - 1]->slave_path();
}

const std::string& FirmwareProcess::stderr_text() {
  if (stderr_fd_ >= 0) read_output_tail(stderr_fd_, kStderrKeepBytes, stderr_text_);
  return stderr_text_;
}

std::unique_ptr<FirmwareProcess> FirmwareProcess::launch(const FirmwareSpec& spec,
                                                         std::string& error) {
  std::unique_ptr<FirmwareProcess> p(new FirmwareProcess(spec));
  if (!p->start(error)) return nullptr;
  return p;
}

bool FirmwareProcess::start(std::string& error) {
  install_termination_handlers();
  const std::string prefix = "firmware '" + spec_.name + "': ";
  std::vector<std::string> argv{spec_.executable};
  std::vector<FdMapping> fds;
  std::vector<int> child_ends;  // closed in the parent after the spawn
  auto close_child_ends = [&] {
    for (int fd : child_ends) close(fd);
  };

  if (!open_usart_ptys(spec_.usarts, ptys_, argv, prefix, error)) return false;

  // Rings for the lockstep channel and the rig-internal buses (channel.hpp):
  // messages through shared memory, the sockets only for doorbells and for
  // seeing the other end go. Not with a SocketCAN bus: that path waits on
  // the lockstep socket for BusReply while it waits on the interface.
  bool use_rings = true;
  for (const CanSpec& c : spec_.cans)
    if (!c.socketcan_interface.empty()) use_rings = false;
  if (use_rings) {
    const int memfd = memfd_create("firmware-rings", MFD_CLOEXEC);
    void* p = memfd >= 0 && ftruncate(memfd, sizeof(hal::host::RingArea)) == 0
                  ? mmap(nullptr, sizeof(hal::host::RingArea), PROT_READ | PROT_WRITE, MAP_SHARED, memfd, 0)
                  : MAP_FAILED;
    if (p == MAP_FAILED) {
      error = prefix + "shared memory for the rings: " + std::strerror(errno);
      if (memfd >= 0) close(memfd);
      return false;
    }
    rings_ = new (p) hal::host::RingArea();
    child_ends.push_back(memfd);
    fds.push_back({memfd, kRingsChildFd});
    argv.push_back("--rings-fd=" + std::to_string(kRingsChildFd));
  }

  int ls_pair[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, ls_pair) != 0) {
    error = prefix + "socketpair: " + std::strerror(errno);
    close_child_ends();
    return false;
  }
  lockstep_fd_ = ls_pair[0];
  lockstep_ = std::make_unique<hal::host::Channel>(lockstep_fd_, rings_ != nullptr ? &rings_->slot[0] : nullptr,
                                                   true);
  child_ends.push_back(ls_pair[1]);
  fds.push_back({ls_pair[1], kLockstepChildFd});
  argv.push_back("--lockstep-fd=" + std::to_string(kLockstepChildFd));

  int next_child_fd = kFirstBusChildFd;
  for (const CanSpec& c : spec_.cans) {
    if (c.bus < 1 || c.bus > 2) {
      error = prefix + "CAN bus " + std::to_string(c.bus) + " is out of range";
      close_child_ends();
      return false;
    }
    Bus bus;
    bus.number = c.bus;
    std::string why;
    if (c.socketcan_interface.empty()) {
      int pair[2];
      if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, pair) != 0) {
        error = prefix + "socketpair: " + std::strerror(errno);
        close_child_ends();
        return false;
      }
      bus.link = hal::host::open_fd_can(pair[0], why, true,
                                        rings_ != nullptr ? &rings_->slot[c.bus] : nullptr, true);
      child_ends.push_back(pair[1]);
      fds.push_back({pair[1], next_child_fd});
      argv.push_back("--can" + std::to_string(c.bus) + "=fd:" + std::to_string(next_child_fd));
      ++next_child_fd;
    } else {
      bus.link = hal::host::open_socketcan(c.socketcan_interface, why);
      bus.shared = true;
      argv.push_back("--can" + std::to_string(c.bus) + "=" + c.socketcan_interface);
    }
    if (!bus.link) {
      error = prefix + why;
      close_child_ends();
      return false;
    }
    buses_.push_back(std::move(bus));
  }
  if (!spec_.camera_shm.empty()) argv.push_back("--camera-shm=" + spec_.camera_shm);
  argv.push_back("--node-id=" + std::to_string(spec_.node_id));
  argv.push_back("--seed=" + std::to_string(spec_.seed));
  if (start_us_ > 0) argv.push_back("--start-us=" + std::to_string(start_us_));
  for (const std::string& a : spec_.extra_args) argv.push_back(a);

  // A restarted firmware writes on after what the first one wrote.
  if (stderr_fd_ < 0) stderr_fd_ = memfd_create("firmware-stderr", MFD_CLOEXEC);
  ++launches_;
  pid_ = spawn_in_own_group(argv, fds, stderr_fd_, error);
  close_child_ends();
  if (pid_ < 0) {
    error = prefix + error;
    return false;
  }
  register_child_group(pid_);

  // Hello, within the reply bound; an early exit (bad arguments) is named.
  const long n = lockstep_->recv(packet_.data(), packet_.size(), static_cast<int>(spec_.reply_timeout_ms));
  if (n <= 0) {
    if (n == -2) {
      fail(Outcome::hung, "sent no Hello within " + std::to_string(spec_.reply_timeout_ms) + " ms");
    } else {
      ended("start-up");
    }
    error = result_.message;
    return false;
  }
  ls::Hello hello;
  const ls::DecodeResult r = ls::decode(packet_.data(), static_cast<size_t>(n), hello);
  if (!r.ok()) {
    error = who() + ": bad Hello: " + ls::to_string(r.error) + " at byte " + std::to_string(r.offset);
    return false;
  }
  for (auto& pty : ptys_)
    if (pty) pty->release_slave();
  return true;
}

bool FirmwareProcess::deliver_usart(uint8_t usart, const uint8_t* data, size_t n, TimeUs first_us,
                                    uint32_t spacing_ns, std::string& error, uint8_t line_flags) {
  if (usart < 1 || usart > 6 || !ptys_[usart - 1]) {
    error = who() + ": has no USART " + std::to_string(usart);
    return false;
  }
  if (n == 0 || pid_ <= 0) return true;  // nobody to receive them (crashed, or rebooting)
  if (!ptys_[usart - 1]->write(data, n, spec_.reply_timeout_ms)) {
    error = who() + ": usart" + std::to_string(usart) + " PTY refused " + std::to_string(n) + " bytes";
    return false;
  }
  for (size_t done = 0; done < n;) {
    const size_t count = n - done > 0xFFFF ? 0xFFFF : n - done;
    ls::ByteRun run{usart, static_cast<uint16_t>(count), spacing_ns,
                    first_us + (static_cast<uint64_t>(done) * spacing_ns) / 1000u, line_flags};
    runs_.push_back(run);
    done += count;
  }
  return true;
}

bool FirmwareProcess::deliver_can(uint8_t bus, const protocols::CanFrame& frame, std::string& error) {
  for (Bus& b : buses_) {
    if (b.number != bus) continue;
    if (!b.link->send(frame)) {
      error = who() + ": can" + std::to_string(bus) + " refused a frame";
      return false;
    }
    ++b.pending_due;
    return true;
  }
  error = who() + ": has no CAN bus " + std::to_string(bus);
  return false;
}

size_t FirmwareProcess::unclaimed_usart_bytes(uint8_t usart) const {
  if (usart < 1 || usart > 6 || !ptys_[usart - 1]) return 0;
  return ptys_[usart - 1]->readable();
}

void FirmwareProcess::hang_up(uint8_t usart) {
  if (usart >= 1 && usart <= 6 && ptys_[usart - 1]) ptys_[usart - 1]->hang_up();
}

void FirmwareProcess::fail(Outcome o, const std::string& what) {
  result_.outcome = o;
  result_.message = who() + " " + what;
  waiting_ = false;
}

void FirmwareProcess::ended(const std::string& during) {
  // The lockstep socket closed: the process is ending. Reap it, bounded.
  int status = 0;
  pid_t r = 0;
  const uint64_t deadline = now_ms() + 2000;
  while ((r = waitpid(pid_, &status, WNOHANG)) == 0 && now_ms() < deadline) {
    timespec ts{0, 1000000};
    nanosleep(&ts, nullptr);
  }
  if (r == 0) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, &status, 0);
  }
  unregister_child_group(pid_);
  const std::string tail = stderr_text();
  std::string detail;
  if (WIFSIGNALED(status)) {
    result_.signal = WTERMSIG(status);
    detail = "crashed: signal " + std::to_string(result_.signal) + " (" +
             strsignal(result_.signal) + ") during " + during;
    result_.outcome = Outcome::crashed;
  } else {
    result_.exit_status = WEXITSTATUS(status);
    detail = "exited with status " + std::to_string(result_.exit_status) + " during " + during;
    if (result_.outcome != Outcome::faulted) result_.outcome = Outcome::exited;
  }
  const std::string prior = result_.outcome == Outcome::faulted ? result_.message + "; " : "";
  result_.message = prior + who() + " " + detail + (tail.empty() ? "" : "; its stderr: " + tail);
  pid_ = -1;
  waiting_ = false;
}

bool FirmwareProcess::begin_quantum(TimeUs end_us, QuantumResult& failure) { return grant(end_us, false, failure); }

bool FirmwareProcess::grant(TimeUs end_us, bool ahead, QuantumResult& failure) {
  result_ = QuantumResult{};
  auto refuse = [&](Outcome o, const std::string& what) {
    failure = QuantumResult{};
    failure.outcome = o;
    failure.message = who() + " " + what;
    return false;
  };
  if (pid_ <= 0) return refuse(Outcome::exited, "is not running");
  if (runs_.size() > ls::kMaxByteRuns || frames_.size() > ls::kMaxFrameEvents ||
      pins_.size() > ls::kMaxPinEvents)
    return refuse(Outcome::protocol_error,
                  "has more deliveries than one grant carries (" + std::to_string(runs_.size()) +
                      " byte runs, " + std::to_string(frames_.size()) + " frames, " +
                      std::to_string(pins_.size()) + " pin edges)");
  std::string why;
  ls::Grant g;
  g.sequence = ahead ? ledger_.grant_ahead(end_us, why) : ledger_.grant(end_us, why);
  if (g.sequence == 0) return refuse(Outcome::protocol_error, why);
  g.end_us = end_us;
  g.n_rx_runs = static_cast<uint8_t>(runs_.size());
  for (size_t i = 0; i < runs_.size(); ++i) g.rx_runs[i] = runs_[i];
  g.n_frames = static_cast<uint8_t>(frames_.size());
  for (size_t i = 0; i < frames_.size(); ++i) g.frames[i] = frames_[i];
  g.n_pin_events = static_cast<uint8_t>(pins_.size());
  for (size_t i = 0; i < pins_.size(); ++i) g.pin_events[i] = pins_[i];
  for (Bus& b : buses_) {
    g.can_rx_due[b.number - 1] = b.pending_due;
    b.pending_due = 0;
    b.received = 0;
  }
  runs_.clear();
  frames_.clear();
  pins_.clear();
  const size_t n = ls::encode(g, packet_.data(), packet_.size());
  if (n == 0 || !lockstep_->send(packet_.data(), n)) {
    result_ = QuantumResult{};
    ledger_.reset();
    ended("grant #" + std::to_string(g.sequence));
    failure = std::move(result_);
    return false;
  }
  bus_now_us_ = end_us;  // until a BusTime says otherwise
  waiting_ = true;
  have_done_ = false;
  return true;
}

bool FirmwareProcess::grant_ahead(TimeUs end_us, QuantumResult& failure) {
  return grant(end_us, true, failure);
}

bool FirmwareProcess::collect_ahead(TimeUs end_us, QuantumResult& failure) {
  std::string why;
  if (ledger_.collect_ahead(end_us, why)) return true;
  failure = QuantumResult{};
  failure.outcome = Outcome::protocol_error;
  failure.message = who() + " " + why;
  return false;
}

void FirmwareProcess::poll_fds(std::vector<pollfd>& out) const {
  out.push_back({lockstep_fd_, POLLIN, 0});
  for (const Bus& b : buses_) out.push_back({b.link->poll_fd(), POLLIN, 0});
}

bool FirmwareProcess::handle_lockstep_packet() {
  const long n = lockstep_->recv(packet_.data(), packet_.size(), 0);
  if (n < 0) return false;  // nothing there
  // Built only for a message about a failure: this runs for every packet.
  auto during = [this] {
    return "grant #" + std::to_string(ledger_.sequence()) + " (to " + std::to_string(ledger_.granted_to_us()) + " us)";
  };
  if (n == 0) {
    ended(during());
    return false;
  }
  const auto len = static_cast<size_t>(n);
  ls::MessageType type{};
  ls::peek_type(packet_.data(), len, type);
  ls::DecodeResult r;
  switch (type) {
    case ls::MessageType::bus_time: {
      ls::BusTime bt;
      r = ls::decode(packet_.data(), len, bt);
      if (r.ok()) bus_now_us_ = bt.now_us;
      break;
    }
    case ls::MessageType::done:
      r = ls::decode(packet_.data(), len, result_.done);
      if (r.ok()) {
        std::string why;
        if (!ledger_.done(result_.done, why)) {
          fail(Outcome::protocol_error, why);
          return false;
        }
        have_done_ = true;
      }
      break;
    case ls::MessageType::fault: {
      ls::Fault f;
      r = ls::decode(packet_.data(), len, f);
      if (r.ok()) {
        result_.outcome = Outcome::faulted;
        result_.message = who() + " faulted: " + std::string(f.text, f.text_bytes);
        waiting_ = false;
        ended(during());
        result_.outcome = Outcome::faulted;
        return false;
      }
      break;
    }
    default:
      fail(Outcome::protocol_error, "sent message type " + std::to_string(static_cast<int>(type)) +
                                        " during " + during());
      return false;
  }
  if (!r.ok()) {
    fail(Outcome::protocol_error, "sent a message that does not decode during " + during() + ": " +
                                      ls::to_string(r.error) + " at byte " + std::to_string(r.offset));
    return false;
  }
  return true;
}

void FirmwareProcess::serve_packet(Bus& b) {
  hal::host::BusPacket in;
  if (b.link->receive_packet(in, 0) != hal::host::LinkRecv::frame) return;
  if (in.kind == hal::host::BusPacket::Kind::request) bus_now_us_ = in.time_us;
  b.received = static_cast<uint16_t>(b.received + in.count);
  // Everything the rig answers to this packet goes back as one packet: the
  // response frames, and when the reply is due if the handler delays it.
  hal::host::BusPacket out;
  out.kind = hal::host::BusPacket::Kind::response;
  bool answer = false;
  for (size_t i = 0; i < in.count; ++i) {
    replies_.frames.clear();
    replies_.due_us = 0;
    if (handler_) handler_(b.number, bus_now_us_, in.frames[i], replies_);
    if (replies_.due_us != 0) {
      answer = true;
      if (replies_.due_us > out.time_us) out.time_us = replies_.due_us;
    }
    for (const auto& reply : replies_.frames) {
      if (out.count == hal::host::BusPacket::kMaxFrames) {
        if (!b.link->send_packet(out)) {
          fail(Outcome::io_error, "can" + std::to_string(b.number) + ": the rig could not send a reply");
          return;
        }
        out.count = 0;
        out.time_us = 0;  // the due time went with the first part
      }
      out.frames[out.count++] = reply;
      answer = true;
    }
  }
  if (answer && !b.link->send_packet(out))
    fail(Outcome::io_error, "can" + std::to_string(b.number) + ": the rig could not send a reply");
}

void FirmwareProcess::serve_bus(size_t index) {
  Bus& b = buses_[index];
  if (b.link->carries_packets()) {
    serve_packet(b);
    return;
  }
  // SocketCAN: BusTime precedes the request on the other socket: take it first.
  while (waiting_ && handle_lockstep_packet() && !have_done_) {
  }
  if (!waiting_) return;
  protocols::CanFrame f;
  const hal::host::LinkRecv r = b.link->receive(f, 0);
  if (r != hal::host::LinkRecv::frame) return;
  if (b.shared) {
    // On a SocketCAN interface this socket also hears the other nodes and
    // the rig's answers to them: only this node's requests are its traffic.
    protocols::SensorCanId id;
    if (protocols::parse_sensor_can_id(f, id) &&
        (id.kind != protocols::SensorFrameKind::request || id.node != (spec_.node_id & 0xFF)))
      return;
  }
  ++b.received;
  BusReplies replies;
  if (handler_) handler_(b.number, bus_now_us_, f, replies);
  if (replies.due_us != 0) {
    // Ahead of the frames, on the other socket: the port takes it once the
    // response is complete (or at once, for kBusReplyNever).
    const size_t n = ls::encode(ls::BusReplyDue{replies.due_us}, packet_.data(), packet_.size());
    if (!lockstep_->send(packet_.data(), n)) {
      fail(Outcome::io_error, "lockstep socket refused a BusReply");
      return;
    }
  }
  for (const auto& reply : replies.frames) {
    if (!b.link->send(reply)) {
      fail(Outcome::io_error, "can" + std::to_string(b.number) + ": the rig could not send a reply");
      return;
    }
  }
}

void FirmwareProcess::finish_done() {
  // Done says how many frames and bytes the firmware put out; all of them
  // must be taken before the quantum counts as complete.
  const uint64_t deadline = now_ms() + spec_.reply_timeout_ms;
  for (size_t i = 0; i < buses_.size(); ++i) {
    Bus& b = buses_[i];
    const uint16_t want = result_.done.can_tx[b.number - 1];
    while (waiting_ && b.received < want) {
      hal::host::Channel* ch = b.link->channel();
      if (ch != nullptr && ch->ring_ready()) {
        serve_bus(i);
        continue;
      }
      pollfd p{b.link->poll_fd(), POLLIN, 0};
      if (ch != nullptr) ch->arm();
      const uint64_t t = now_ms();
      const bool ready = ch != nullptr && ch->ring_ready();  // came just before arm()
      const int pr = ready || t >= deadline ? 0 : poll(&p, 1, static_cast<int>(deadline - t));
      if (ch != nullptr) ch->disarm();
      if (pr > 0 && ch != nullptr && ch->ringed()) ch->drain_doorbells();
      if (!ready && !(ch != nullptr && ch->ring_ready()) && (pr <= 0 || now_ms() >= deadline)) {
        fail(Outcome::io_error, "named " + std::to_string(want) + " frames on can" +
                                    std::to_string(b.number) + ", " + std::to_string(b.received) +
                                    " arrived");
        return;
      }
      serve_bus(i);
    }
  }
  std::array<size_t, 6> want{};
  for (size_t i = 0; i < result_.done.n_tx_runs; ++i)
    want[result_.done.tx_runs[i].usart - 1] += result_.done.tx_runs[i].count;
  for (size_t u = 0; u < 6; ++u) {
    if (want[u] == 0) continue;
    result_.tx[u].resize(want[u]);
    size_t got = 0;
    if (!ptys_[u] || !ptys_[u]->read_exact(result_.tx[u].data(), want[u], spec_.reply_timeout_ms, got)) {
      fail(Outcome::io_error, "named " + std::to_string(want[u]) + " bytes on usart" +
                                  std::to_string(u + 1) + ", " + std::to_string(got) + " arrived");
      return;
    }
  }
  result_.outcome = Outcome::done;
  waiting_ = false;
}

bool FirmwareProcess::ring_ready() const {
  if (lockstep_->ring_ready()) return true;
  for (const Bus& b : buses_)
    if (const hal::host::Channel* ch = b.link->channel(); ch != nullptr && ch->ring_ready()) return true;
  return false;
}

bool FirmwareProcess::ringed() const { return lockstep_->ringed(); }

void FirmwareProcess::arm_rings(bool on) {
  auto set = [on](hal::host::Channel* ch) {
    if (ch == nullptr) return;
    if (on) ch->arm();
    else ch->disarm();
  };
  set(lockstep_.get());
  for (Bus& b : buses_) set(b.link->channel());
}

void FirmwareProcess::service(const pollfd* fds) {
  if (!waiting_) return;
  // fds == nullptr: only what is waiting in the rings (no system call).
  const bool ls_signalled = fds != nullptr && fds[0].revents != 0;
  if (ls_signalled && lockstep_->ringed()) lockstep_->drain_doorbells();  // EOF: recv() says 0
  if (ls_signalled || lockstep_->ring_ready()) {
    while (waiting_ && handle_lockstep_packet() && !have_done_) {
    }
  }
  for (size_t i = 0; i < buses_.size() && waiting_; ++i) {
    hal::host::Channel* ch = buses_[i].link->channel();
    const bool signalled = fds != nullptr && fds[1 + i].revents != 0;
    if (signalled && ch != nullptr && ch->ringed()) ch->drain_doorbells();
    if (signalled || (ch != nullptr && ch->ring_ready())) serve_bus(i);
    while (waiting_ && ch != nullptr && ch->ring_ready()) serve_bus(i);
  }
  if (waiting_ && have_done_) finish_done();
}

void FirmwareProcess::on_deadline() {
  if (!waiting_) return;
  fail(Outcome::hung, "hung: no Done for grant #" + std::to_string(ledger_.sequence()) + " (to " +
                          std::to_string(ledger_.granted_to_us()) + " us) within " +
                          std::to_string(spec_.reply_timeout_ms) + " ms of wall time");
  kill(-pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  unregister_child_group(pid_);
  pid_ = -1;
}

void FirmwareProcess::reap_group() {
  if (pid_ <= 0) return;
  kill(-pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  unregister_child_group(pid_);
  pid_ = -1;
}

bool FirmwareProcess::crash(std::string& how, std::string& error) {
  if (pid_ <= 0 || waiting_) {
    error = who() + (pid_ <= 0 ? " is not running" : " has a grant open") + ": cannot crash it now";
    return false;
  }
  // SIGKILL: no handler (a sanitizer's, the firmware's) can turn it into
  // something else, and it leaves no core file behind.
  kill(-pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  unregister_child_group(pid_);
  how = WIFSIGNALED(status) ? std::string("ended by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                                  strsignal(WTERMSIG(status)) + ")"
                            : "exited with status " + std::to_string(WEXITSTATUS(status));
  pid_ = -1;
  ledger_.reset();
  return true;
}

bool FirmwareProcess::stop_answering(std::string& error) {
  if (pid_ <= 0 || waiting_) {
    error = who() + (pid_ <= 0 ? " is not running" : " has a grant open") + ": cannot stop it now";
    return false;
  }
  if (kill(-pid_, SIGSTOP) != 0) {
    error = who() + ": SIGSTOP: " + std::strerror(errno);
    return false;
  }
  return true;
}

bool FirmwareProcess::restart(TimeUs start_us, std::string& error) {
  if (waiting_) {
    error = who() + " has a grant open: cannot restart it now";
    return false;
  }
  reap_group();
  // Everything of the old process goes: its channels (before the rings they
  // may point into), PTYs, and whatever was delivered for it.
  buses_.clear();
  lockstep_.reset();
  if (lockstep_fd_ >= 0) close(lockstep_fd_);
  lockstep_fd_ = -1;
  if (rings_ != nullptr) munmap(rings_, sizeof(hal::host::RingArea));
  rings_ = nullptr;
  for (auto& pty : ptys_) pty.reset();
  runs_.clear();
  frames_.clear();
  pins_.clear();
  ledger_ = rig::lockstep::GrantLedger{};
  have_done_ = false;
  result_ = QuantumResult{};
  start_us_ = start_us;
  return start(error);
}

QuantumResult FirmwareProcess::run_until(TimeUs end_us) { return rig::endpoint::run_until(*this, end_us); }

double FirmwareProcess::cpu_s() const { return pid_ > 0 ? process_cpu_s(pid_) : 0.0; }

QuantumResult FirmwareProcess::shutdown() {
  result_ = QuantumResult{};
  if (pid_ <= 0) {
    result_.outcome = Outcome::exited;
    result_.message = "firmware '" + spec_.name + "' had already ended";
    return result_;
  }
  const size_t n = ls::encode_shutdown(packet_.data(), packet_.size());
  lockstep_->send(packet_.data(), n);
  // Wait for the socket to close (the process ends), bounded.
  waiting_ = true;
  const uint64_t deadline = now_ms() + spec_.reply_timeout_ms;
  while (waiting_) {
    const uint64_t t = now_ms();
    const long r = t < deadline ? lockstep_->recv(packet_.data(), packet_.size(), static_cast<int>(deadline - t)) : -2;
    if (r < 0) {
      fail(Outcome::hung, "did not exit within " + std::to_string(spec_.reply_timeout_ms) +
                              " ms of Shutdown");
      kill(-pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      unregister_child_group(pid_);
      pid_ = -1;
      break;
    }
    if (r == 0) ended("shutdown");
  }
  return std::move(result_);
}

}  // namespace rig::process
