#include "rig/process/free_running_process.hpp"

#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "hal/host/can_link.hpp"
#include "rig/process/child_guard.hpp"
#include "rig/process/process_cpu.hpp"
#include "rig/process/pty_pair.hpp"
#include "spawn.hpp"
#include "usart_ptys.hpp"

namespace rig::process {

namespace {

constexpr int kFirstBusChildFd = 11;
constexpr size_t kStderrKeepBytes = 4096;

uint64_t now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000u + static_cast<uint64_t>(ts.tv_nsec) / 1000000u;
}

}  // namespace

std::unique_ptr<FreeRunningProcess> FreeRunningProcess::launch(const FirmwareSpec& spec, std::string& error) {
  std::unique_ptr<FreeRunningProcess> p(new FreeRunningProcess(spec));
  if (!p->start(error)) return nullptr;
  return p;
}

FreeRunningProcess::FreeRunningProcess(FirmwareSpec spec) : spec_(std::move(spec)) {}

FreeRunningProcess::~FreeRunningProcess() {
  if (pid_ > 0) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    unregister_child_group(pid_);
  }
  if (stderr_fd_ >= 0) close(stderr_fd_);
}

std::string FreeRunningProcess::who() const {
  return "firmware '" + spec_.name + "' (free-running, pid " + std::to_string(pid_) + ")";
}

std::string FreeRunningProcess::slave_path(uint8_t usart) const {
  if (usart < 1 || usart > 6 || !ptys_[usart - 1]) return "";
  return ptys_[usart - 1]->slave_path();
}

double FreeRunningProcess::cpu_s() const { return pid_ > 0 ? process_cpu_s(pid_) : 0.0; }

const std::string& FreeRunningProcess::stderr_text() {
  if (stderr_fd_ >= 0) read_output_tail(stderr_fd_, kStderrKeepBytes, stderr_text_);
  return stderr_text_;
}

bool FreeRunningProcess::start(std::string& error) {
  install_termination_handlers();
  const std::string prefix = "firmware '" + spec_.name + "': ";
  std::vector<std::string> argv{spec_.executable};
  std::vector<FdMapping> fds;
  std::vector<int> child_ends;
  auto close_child_ends = [&] {
    for (int fd : child_ends) close(fd);
  };
  if (!open_usart_ptys(spec_.usarts, ptys_, argv, prefix, error)) return false;
  int next_child_fd = kFirstBusChildFd;
  for (const CanSpec& c : spec_.cans) {
    if (c.bus < 1 || c.bus > 2 || !c.socketcan_interface.empty()) {
      error = prefix + "CAN bus " + std::to_string(c.bus) +
              (c.socketcan_interface.empty() ? " is out of range" : ": SocketCAN is not supported free-running");
      close_child_ends();
      return false;
    }
    int pair[2];
    if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, pair) != 0) {
      error = prefix + "socketpair: " + std::strerror(errno);
      close_child_ends();
      return false;
    }
    std::string why;
    Bus bus;
    bus.number = c.bus;
    bus.link = hal::host::open_fd_can(pair[0], why, true, nullptr, true);
    if (!bus.link) {
      close(pair[1]);
      error = prefix + why;
      close_child_ends();
      return false;
    }
    child_ends.push_back(pair[1]);
    fds.push_back({pair[1], next_child_fd});
    argv.push_back("--can" + std::to_string(c.bus) + "=fd:" + std::to_string(next_child_fd));
    ++next_child_fd;
    buses_.push_back(std::move(bus));
  }
  if (!spec_.camera_shm.empty()) argv.push_back("--camera-shm=" + spec_.camera_shm);
  argv.push_back("--node-id=" + std::to_string(spec_.node_id));
  argv.push_back("--seed=" + std::to_string(spec_.seed));
  for (const std::string& a : spec_.extra_args) argv.push_back(a);
  stderr_fd_ = memfd_create("firmware-stderr", MFD_CLOEXEC);
  pid_ = spawn_in_own_group(argv, fds, stderr_fd_, error);
  close_child_ends();
  if (pid_ < 0) {
    error = prefix + error;
    return false;
  }
  register_child_group(pid_);
  // The PTY slaves stay open on the rig's side for the whole run: with no
  // Hello there is no moment at which the firmware is known to have opened
  // them, and a master whose slave was never opened reads EIO. An exit is
  // seen by waitpid (check_exit) instead of as a hang-up.
  return true;
}

std::string FreeRunningProcess::describe_status(int status) const {
  if (WIFSIGNALED(status))
    return "crashed: signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

void FreeRunningProcess::check_exit() {
  if (pid_ <= 0) return;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) != pid_) return;
  kill(-pid_, SIGKILL);  // anything it forked
  unregister_child_group(pid_);
  const std::string tail = stderr_text();
  failure_ = who() + " " + describe_status(status) + " while running" + (tail.empty() ? "" : "; its stderr: " + tail);
  pid_ = -1;
}

bool FreeRunningProcess::write_usart(uint8_t usart, const uint8_t* data, size_t n, std::string& error) {
  if (usart < 1 || usart > 6 || !ptys_[usart - 1]) {
    error = "USART" + std::to_string(usart) + " is not wired";
    return false;
  }
  if (pid_ <= 0 || n == 0) return true;  // lost, as bytes sent to a board without power
  if (ptys_[usart - 1]->write(data, n, spec_.reply_timeout_ms)) return true;
  error = who() + " USART" + std::to_string(usart) + ": " + std::to_string(n) + " bytes not taken within " +
          std::to_string(spec_.reply_timeout_ms) + " ms";
  return false;
}

void FreeRunningProcess::poll_fds(std::vector<pollfd>& out) const {
  for (const auto& p : ptys_)
    if (p && !p->hung_up()) out.push_back({p->master_fd(), POLLIN, 0});
  for (const Bus& b : buses_) out.push_back({b.link->poll_fd(), POLLIN, 0});
}

void FreeRunningProcess::service(const pollfd* fds, TimeUs now_us, rig::endpoint::FreeRunOutput& out) {
  size_t k = 0;
  for (size_t u = 0; u < ptys_.size(); ++u) {
    PtyPair* p = ptys_[u].get();
    if (!p || p->hung_up()) continue;
    const bool ready = fds != nullptr && (fds[k].revents & POLLIN) != 0;
    ++k;
    if (!ready) continue;
    uint8_t buf[512];
    for (;;) {
      const ssize_t r = ::read(p->master_fd(), buf, sizeof buf);
      if (r <= 0) break;
      out.rx[u].insert(out.rx[u].end(), buf, buf + r);
    }
  }
  for (Bus& b : buses_) {
    const bool ready = fds != nullptr && (fds[k].revents & (POLLIN | POLLHUP)) != 0;
    ++k;
    if (ready) serve_bus(b, now_us, out);
  }
  check_exit();
}

void FreeRunningProcess::serve_bus(Bus& b, TimeUs now_us, rig::endpoint::FreeRunOutput& out) {
  hal::host::BusPacket in;
  while (b.link->receive_packet(in, 0) == hal::host::LinkRecv::frame) {
    hal::host::BusPacket reply;
    reply.kind = hal::host::BusPacket::Kind::response;
    bool answer = false;
    for (size_t i = 0; i < in.count; ++i) {
      protocols::MotorReport m;
      if (in.kind == hal::host::BusPacket::Kind::frames && protocols::decode_motor_report(in.frames[i], m)) {
        out.motors.push_back(m);
        continue;
      }
      replies_.frames.clear();
      replies_.due_us = 0;
      // The rig's time, not the packet's: a free-running port stamps none
      // (its clock is not the trial's).
      if (handler_) handler_(b.number, now_us, in.frames[i], replies_);
      if (replies_.due_us != 0) {
        answer = true;
        if (replies_.due_us > reply.time_us) reply.time_us = replies_.due_us;
      }
      for (const auto& f : replies_.frames) {
        if (reply.count == hal::host::BusPacket::kMaxFrames) {
          if (!b.link->send_packet(reply) && failure_.empty())
            failure_ = who() + " can" + std::to_string(b.number) + ": the rig could not send a reply";
          reply.count = 0;
          reply.time_us = 0;
        }
        reply.frames[reply.count++] = f;
        answer = true;
      }
    }
    if (answer && !b.link->send_packet(reply) && failure_.empty())
      failure_ = who() + " can" + std::to_string(b.number) + ": the rig could not send a reply";
  }
}

QuantumResult FreeRunningProcess::shutdown(TimeUs now_us_at_shutdown) {
  QuantumResult r;
  if (pid_ <= 0) {
    r.outcome = Outcome::exited;
    r.message = "firmware '" + spec_.name + "' had already ended";
    return r;
  }
  kill(pid_, SIGTERM);
  // Its buses are still served while it winds down: a transaction in
  // flight must be answered before it can see running() turn false.
  const uint64_t deadline = now_ms() + spec_.reply_timeout_ms;
  std::vector<pollfd> fds;
  rig::endpoint::FreeRunOutput ignored;
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid_, &status, WNOHANG);
    if (w == pid_) break;
    if (now_ms() >= deadline) {
      kill(-pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      unregister_child_group(pid_);
      r.outcome = Outcome::hung;
      r.message = who() + " did not exit within " + std::to_string(spec_.reply_timeout_ms) + " ms of SIGTERM";
      pid_ = -1;
      return r;
    }
    fds.clear();
    for (const Bus& b : buses_) fds.push_back({b.link->poll_fd(), POLLIN, 0});
    if (poll(fds.data(), fds.size(), 1) > 0) {
      ignored.clear();
      for (size_t i = 0; i < fds.size(); ++i)
        if (fds[i].revents != 0) serve_bus(buses_[i], now_us_at_shutdown, ignored);
    }
  }
  kill(-pid_, SIGKILL);  // anything it forked
  unregister_child_group(pid_);
  pid_ = -1;
  if (WIFSIGNALED(status)) {
    r.outcome = Outcome::crashed;
    r.signal = WTERMSIG(status);
  } else {
    r.outcome = Outcome::exited;
    r.exit_status = WEXITSTATUS(status);
  }
  r.message = who() + " " + describe_status(status) + " at shutdown";
  return r;
}

}  // namespace rig::process
