// stm32f4-standin: a board image in the STM32F407 emulator, free-running on
// the wall clock, standing in for the real board on the devices a board's
// adapters would present: each USART named on the command line is a PTY
// (the USB-serial adapter's /dev/ttyUSBn), CAN1 a SocketCAN interface (the
// gs_usb adapter's can0, or vcan0). scripts/board-standin.sh fc --image ELF
// starts it for fc-firmware-hil.elf (docs/boards.md).
//
// The emulated core runs in 1 ms steps, each started no earlier than its
// wall-clock time (it never runs ahead of the wall clock; when the host is
// too slow it falls behind, counted and reported at the end, and its own
// clock runs slow as a whole). Bytes read from a PTY enter the USART's RX
// line at the start of the next step, one frame time apart at the baud the
// image set; bytes it sends are written to the PTY at the end of the step
// (dropped and counted when nobody reads and the PTY is full: the board
// never waits on the host). Frames it sends on CAN1 go to the interface
// as bxCAN finishes them (acknowledged: the interface is the other node);
// frames read from the interface go onto its bus at the next step. Except
// for the sensor bus's answers: when the image has sent the last frame of
// a sensor-bus request (protocols/sensor_bus.hpp), the core waits, up to
// --reply-wait-ms of wall time (default 200), for the response frames of
// that transaction and receives them right behind the request, as the
// lockstep rig's server answers. A rig over a USB-CAN adapter or inside
// User-Mode Linux answers in a millisecond or more, beyond the HIL image's
// 1 ms transaction timeouts; waiting makes the stand-in a board whose rig
// answers within the bus time. --reply-wait-ms 0 does not wait (the real
// board's timing: every late answer is a timeout on its own clock).
//
// usage: stm32f4-standin IMAGE.elf --usart N... [--can1 IFACE] [--start-on-input]
//                        [--reply-wait-ms MS] [--max-s S]
// Prints one line "usartN=/dev/pts/K" per USART (in the order given), then
// "can1=IFACE", then "ready", and runs until SIGINT or SIGTERM (exit 0),
// the image's end (its exit status, or 1 for an emulation error, named on
// stderr) or --max-s simulated seconds (exit 0). --start-on-input holds the
// core in reset until the first byte arrives on any of its PTYs (a HIL FC
// probes its sensors at boot: they answer only once the rig serves the bus).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "hal/host/can_link.hpp"
#include "protocols/sensor_bus.hpp"
#include "pty_pair.hpp"
#include "rig/board/board_endpoint.hpp"
#include "rig/endpoint/lockstep.hpp"

namespace {

using board_standin::Pty;
using board_standin::open_pty;
using board_standin::close_pty;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

uint64_t wall_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000u + static_cast<uint64_t>(ts.tv_nsec) / 1000u;
}

void sleep_until_wall_us(uint64_t t_us) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_us / 1000000u);
  ts.tv_nsec = static_cast<long>((t_us % 1000000u) * 1000u);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !g_stop) {
  }
}

struct Args {
  std::string image;
  std::vector<uint8_t> usarts;
  std::string can1;
  bool start_on_input = false;
  double max_s = 0.0;  // 0: until stopped
  int reply_wait_ms = 200;
};

// Follows the sensor-bus requests the image sends, to know when one is
// complete (its header's tx_len gives its frame count).
class RequestTracker {
 public:
  // True when `f` completes a request; its node and transaction in `id`.
  bool completes(const protocols::CanFrame& f, protocols::SensorCanId& id) {
    if (!protocols::parse_sensor_can_id(f, id) || id.kind != protocols::SensorFrameKind::request) return false;
    if (id.segment == 0) {
      if (f.dlc < 5) return false;
      node_ = id.node;
      txn_ = id.txn;
      frames_total_ = protocols::sensor_frames_for(f.data[3]);
      frames_seen_ = 1;
    } else if (id.node == node_ && id.txn == txn_ && frames_seen_ > 0) {
      ++frames_seen_;
    } else {
      return false;
    }
    if (frames_seen_ != frames_total_) return false;
    frames_seen_ = 0;
    return true;
  }

 private:
  uint8_t node_ = 0, txn_ = 0;
  size_t frames_total_ = 0, frames_seen_ = 0;
};

// True, with the response's frames in `out`, when they arrived within
// wait_ms; frames of anything else that arrive meanwhile go to `others`.
bool await_response(hal::host::CanLink& can, const protocols::SensorCanId& request, int wait_ms,
                    std::vector<protocols::CanFrame>& out, std::vector<protocols::CanFrame>& others) {
  out.clear();
  size_t expected = 0;
  const uint64_t deadline = wall_us() + static_cast<uint64_t>(wait_ms) * 1000u;
  while (!g_stop) {
    const uint64_t now = wall_us();
    if (now >= deadline) return false;
    protocols::CanFrame f;
    const int left_ms = static_cast<int>((deadline - now + 999) / 1000);
    const hal::host::LinkRecv r = can.receive(f, left_ms);
    if (r == hal::host::LinkRecv::closed) return false;
    if (r != hal::host::LinkRecv::frame) continue;
    protocols::SensorCanId id;
    const bool ours = protocols::parse_sensor_can_id(f, id) && id.kind == protocols::SensorFrameKind::response &&
                      id.node == request.node && id.txn == request.txn;
    if (!ours) {
      others.push_back(f);
      continue;
    }
    if (id.segment == 0) expected = protocols::sensor_frames_for(f.dlc >= 5 ? f.data[4] : 0);
    out.push_back(f);
    if (expected > 0 && out.size() >= expected) return true;
  }
  return false;
}

int usage(const char* why) {
  std::fprintf(stderr, "stm32f4-standin: %s\n", why);
  std::fprintf(stderr,
               "usage: stm32f4-standin IMAGE.elf --usart N... [--can1 IFACE] [--start-on-input] [--max-s S]\n"
               "  --usart N         USART N (1..6) on a new PTY, printed as usartN=/dev/pts/K\n"
               "  --can1 IFACE      CAN1 on the SocketCAN interface IFACE (can0, vcan0)\n"
               "  --start-on-input  hold the core in reset until a byte arrives on a PTY\n"
               "  --reply-wait-ms MS  wait up to MS of wall time for a sensor-bus answer before the\n"
               "                    core goes on (default 200; 0: never wait)\n"
               "  --max-s S         stop after S simulated seconds\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const bool has_value = i + 1 < argc;
    if (s == "--usart" && has_value) {
      const std::string v = argv[++i];
      if (v.size() != 1 || v[0] < '1' || v[0] > '6') return usage(("--usart '" + v + "': expected 1..6").c_str());
      const auto n = static_cast<uint8_t>(v[0] - '0');
      for (uint8_t u : a.usarts)
        if (u == n) return usage((std::string("--usart ") + argv[i] + " given twice").c_str());
      a.usarts.push_back(n);
    } else if (s == "--can1" && has_value) {
      a.can1 = argv[++i];
    } else if (s == "--max-s" && has_value) {
      char* end = nullptr;
      a.max_s = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(a.max_s > 0.0 && a.max_s <= 86400.0))
        return usage((std::string("--max-s '") + argv[i] + "': expected seconds in (0, 86400]").c_str());
    } else if (s == "--reply-wait-ms" && has_value) {
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || v < 0 || v > 10000)
        return usage((std::string("--reply-wait-ms '") + argv[i] + "': expected milliseconds in 0..10000").c_str());
      a.reply_wait_ms = static_cast<int>(v);
    } else if (s == "--start-on-input") {
      a.start_on_input = true;
    } else if (s.rfind("--", 0) == 0) {
      return usage(("unknown option or missing value: '" + s + "'").c_str());
    } else if (a.image.empty()) {
      a.image = s;
    } else {
      return usage(("a second image: '" + s + "'").c_str());
    }
  }
  if (a.image.empty()) return usage("name the board image (.elf)");
  if (a.usarts.empty() && a.can1.empty()) return usage("give at least one --usart or --can1: nothing would reach the board");

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);

  std::string error;
  std::vector<Pty> ptys(a.usarts.size());
  for (size_t i = 0; i < a.usarts.size(); ++i) {
    if (!open_pty(a.usarts[i], ptys[i], error)) {
      std::fprintf(stderr, "stm32f4-standin: %s\n", error.c_str());
      return 1;
    }
  }
  std::unique_ptr<hal::host::CanLink> can;
  if (!a.can1.empty()) {
    can = hal::host::open_socketcan(a.can1, error);
    if (!can) {
      std::fprintf(stderr, "stm32f4-standin: CAN1: %s\n", error.c_str());
      return 1;
    }
  }

  std::unique_ptr<rig::board::BoardEndpoint> board;
  try {
    board = std::make_unique<rig::board::BoardEndpoint>(rig::board::BoardEndpointConfig{"stand-in", a.image, {}});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stm32f4-standin: %s\n", e.what());
    return 1;
  }
  uint64_t can_out = 0, can_out_failed = 0, can_in = 0, can_rejected = 0, answers_awaited = 0, answers_missed = 0;
  RequestTracker requests;
  std::vector<protocols::CanFrame> backlog;  // frames read while awaiting an answer: the next step's
  if (can) {
    board->set_bus_handler([&](uint8_t, rig::endpoint::TimeUs, const protocols::CanFrame& f,
                               rig::endpoint::BusReplies& replies) {
      if (can->send(f)) ++can_out;
      else ++can_out_failed;
      replies.due_us = protocols::lockstep::kBusReplyNever;  // by default it comes over the interface later
      protocols::SensorCanId id;
      if (a.reply_wait_ms == 0 || !requests.completes(f, id)) return;
      ++answers_awaited;
      if (await_response(*can, id, a.reply_wait_ms, replies.frames, backlog)) {
        can_in += replies.frames.size();
        replies.due_us = 0;  // right behind the request
      } else {
        ++answers_missed;
        backlog.insert(backlog.end(), replies.frames.begin(), replies.frames.end());
        replies.frames.clear();
      }
    });
  }

  for (const Pty& p : ptys) std::printf("usart%u=%s\n", unsigned{p.usart}, p.path.c_str());
  if (can) std::printf("can1=%s\n", a.can1.c_str());
  std::printf("ready\n");
  std::fflush(stdout);

  // One poll a step for every input (each system call is dear inside
  // User-Mode Linux): the PTYs, then the interface.
  std::vector<pollfd> fds;
  for (const Pty& p : ptys) fds.push_back(pollfd{p.master, POLLIN, 0});
  if (can) fds.push_back(pollfd{can->poll_fd(), POLLIN, 0});
  if (a.start_on_input) {
    while (!g_stop) {
      for (auto& f : fds) f.revents = 0;
      if (poll(fds.data(), ptys.size(), 100) > 0) break;
    }
  }

  constexpr uint64_t kStepUs = 1000;
  const uint64_t max_us = a.max_s > 0 ? static_cast<uint64_t>(a.max_s * 1e6) : UINT64_MAX;
  const uint64_t wall0 = wall_us();
  uint64_t sim_us = 0, worst_behind_us = 0, late_steps = 0, steps = 0;
  int status = 0;
  std::array<uint8_t, 4096> buf{};
  while (!g_stop && sim_us < max_us) {
    for (size_t i = 0; i < ptys.size(); ++i) {
      Pty& p = ptys[i];
      if ((fds[i].revents & POLLIN) == 0) continue;
      const ssize_t n = read(p.master, buf.data(), buf.size());
      if (n <= 0) continue;
      p.bytes_in += static_cast<uint64_t>(n);
      uint64_t frame_ps = board->machine().usart(p.usart).frame_ps();
      if (frame_ps == 0) frame_ps = 86'805'556;  // BRR not set yet: a 115200-baud frame (lost anyway: RE off)
      const auto spacing_ns = static_cast<uint32_t>(frame_ps / 1000u);
      if (!board->deliver_usart(p.usart, buf.data(), static_cast<size_t>(n), sim_us + frame_ps / 1'000'000u + 1,
                                spacing_ns, error)) {
        std::fprintf(stderr, "stm32f4-standin: %s\n", error.c_str());
        return 1;
      }
    }
    if (can) {
      for (const protocols::CanFrame& f : backlog) {
        ++can_in;
        if (!board->deliver_can(f, sim_us, error)) {
          std::fprintf(stderr, "stm32f4-standin: %s\n", error.c_str());
          return 1;
        }
      }
      backlog.clear();
      protocols::CanFrame f;
      const bool readable = (fds.back().revents & POLLIN) != 0;
      while (readable) {  // until the socket is drained
        const hal::host::LinkRecv r = can->receive(f, 0);
        if (r == hal::host::LinkRecv::rejected) { ++can_rejected; continue; }
        if (r != hal::host::LinkRecv::frame) break;
        ++can_in;
        if (!board->deliver_can(f, sim_us, error)) {
          std::fprintf(stderr, "stm32f4-standin: %s\n", error.c_str());
          return 1;
        }
      }
    }
    const rig::endpoint::QuantumResult q = rig::endpoint::run_until(*board, sim_us + kStepUs);
    if (!q.ok()) {
      std::fprintf(stderr, "stm32f4-standin: %s\n", q.message.c_str());
      status = q.outcome == rig::endpoint::Outcome::exited && q.exit_status > 0 ? q.exit_status : 1;
      break;
    }
    for (Pty& p : ptys) {
      const auto& bytes = q.tx[p.usart - 1u];
      size_t off = 0;
      while (off < bytes.size()) {
        const ssize_t w = write(p.master, bytes.data() + off, bytes.size() - off);
        if (w <= 0) break;  // full (nobody reads) or gone: the rest is dropped
        off += static_cast<size_t>(w);
      }
      p.bytes_out += off;
      p.bytes_dropped += bytes.size() - off;
    }
    sim_us += kStepUs;
    ++steps;
    // Inputs that came meanwhile, or during the wait for the next step's
    // time on the wall clock (a poll woken early by one sleeps the rest).
    const uint64_t due = wall0 + sim_us;
    const uint64_t now = wall_us();
    for (auto& f : fds) f.revents = 0;
    const int timeout_ms = now < due ? static_cast<int>((due - now) / 1000u) : 0;
    (void)poll(fds.data(), fds.size(), timeout_ms);
    if (now < due) {
      sleep_until_wall_us(due);  // the rest: the poll's timeout is in whole ms, or it woke early
    } else if (now - due > kStepUs) {
      ++late_steps;
      if (now - due > worst_behind_us) worst_behind_us = now - due;
    }
  }
  const double wall_s = static_cast<double>(wall_us() - wall0) * 1e-6;
  const rig::board::EmulationStats e = board->emulation_stats();
  std::fprintf(stderr,
               "stm32f4-standin: %.3f s simulated in %.3f s of wall time; %llu of %llu steps more than a step "
               "behind the wall clock, worst %.1f ms; %.1f M instructions per simulated second, awake %.1f %%\n",
               static_cast<double>(sim_us) * 1e-6, wall_s, static_cast<unsigned long long>(late_steps),
               static_cast<unsigned long long>(steps), static_cast<double>(worst_behind_us) * 1e-3,
               e.instructions_per_s() * 1e-6, 100.0 * e.awake_fraction());
  for (const Pty& p : ptys)
    std::fprintf(stderr, "stm32f4-standin: usart%u %s: %llu bytes in, %llu out, %llu dropped (PTY full)\n",
                 unsigned{p.usart}, p.path.c_str(), static_cast<unsigned long long>(p.bytes_in),
                 static_cast<unsigned long long>(p.bytes_out), static_cast<unsigned long long>(p.bytes_dropped));
  if (can)
    std::fprintf(stderr, "stm32f4-standin: can1 %s: %llu frames out (%llu refused by the interface), %llu in, "
                 "%llu rejected; %llu sensor-bus answers awaited, %llu not within %d ms\n", a.can1.c_str(),
                 static_cast<unsigned long long>(can_out), static_cast<unsigned long long>(can_out_failed),
                 static_cast<unsigned long long>(can_in), static_cast<unsigned long long>(can_rejected),
                 static_cast<unsigned long long>(answers_awaited), static_cast<unsigned long long>(answers_missed),
                 a.reply_wait_ms);
  for (Pty& p : ptys) close_pty(p);
  return status;
}
