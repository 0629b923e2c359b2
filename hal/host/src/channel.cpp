#include "hal/host/channel.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

#include "seqpacket_io.hpp"
#include "wall_clock.hpp"

namespace hal::host {
namespace {

constexpr long kEmpty = -3;
constexpr size_t kHeaderBytes = 8;  // u32 length, u32 zero: keeps records 8-byte aligned
constexpr uint64_t kFullWaitNs = 5'000'000'000ull;

size_t record_bytes(size_t n) { return kHeaderBytes + ((n + 7) & ~size_t{7}); }

void copy_in(Ring& r, uint64_t pos, const uint8_t* src, size_t n) {
  const size_t at = static_cast<size_t>(pos & (Ring::kBytes - 1));
  const size_t first = n < Ring::kBytes - at ? n : Ring::kBytes - at;
  std::memcpy(r.data + at, src, first);
  if (first < n) std::memcpy(r.data, src + first, n - first);
}

void copy_out(const Ring& r, uint64_t pos, uint8_t* dst, size_t n) {
  const size_t at = static_cast<size_t>(pos & (Ring::kBytes - 1));
  const size_t first = n < Ring::kBytes - at ? n : Ring::kBytes - at;
  std::memcpy(dst, r.data + at, first);
  if (first < n) std::memcpy(dst + first, r.data, n - first);
}

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

Channel::Channel(int fd, ChannelRings* rings, bool rig_side) : fd_(fd) {
  if (rings != nullptr) {
    out_ = rig_side ? &rings->to_port : &rings->to_rig;
    in_ = rig_side ? &rings->to_rig : &rings->to_port;
  }
}

bool Channel::send(const uint8_t* data, size_t n) {
  if (!ringed()) return send_packet(fd_, data, n);
  if (n == 0 || n > 0xFFFF || record_bytes(n) > Ring::kBytes) return false;
  const size_t need = record_bytes(n);
  const uint64_t head = out_->head.load(std::memory_order_relaxed);
  // Full only when the reader has stopped reading: wait a bounded while.
  uint64_t give_up = 0;
  while (Ring::kBytes - (head - out_->tail.load(std::memory_order_acquire)) < need) {
    const uint64_t now = wall_now_ns();
    if (give_up == 0) give_up = now + kFullWaitNs;
    if (now >= give_up || peer_closed_) return false;
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, 1) > 0 && !drain_doorbells()) return false;  // the reader is gone
  }
  const uint8_t header[kHeaderBytes] = {static_cast<uint8_t>(n), static_cast<uint8_t>(n >> 8), 0, 0, 0, 0, 0, 0};
  copy_in(*out_, head, header, kHeaderBytes);
  copy_in(*out_, head + kHeaderBytes, data, n);
  // Publish, then look whether the reader said it is blocking; it sets that
  // flag before its last look at head, so one of the two sees the other.
  out_->head.store(head + need, std::memory_order_seq_cst);
  std::atomic_thread_fence(std::memory_order_seq_cst);
  if (out_->waiting.load(std::memory_order_seq_cst) != 0) {
    const uint8_t bell = 1;
    for (;;) {
      const ssize_t w = ::send(fd_, &bell, 1, MSG_DONTWAIT | MSG_NOSIGNAL);
      if (w == 1 || (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))) break;  // full: bells are waiting
      if (w < 0 && errno == EINTR) continue;
      return false;  // the reader is gone
    }
  }
  return true;
}

long Channel::take(uint8_t* out, size_t cap, bool consume) {
  const uint64_t tail = in_->tail.load(std::memory_order_relaxed);
  const uint64_t head = in_->head.load(std::memory_order_acquire);
  if (head == tail) return kEmpty;
  uint8_t header[kHeaderBytes];
  copy_out(*in_, tail, header, kHeaderBytes);
  const size_t n = static_cast<size_t>(header[0]) | static_cast<size_t>(header[1]) << 8;
  if (n == 0 || head - tail < record_bytes(n)) return -1;  // corrupt: never expected
  const long result = n <= cap ? static_cast<long>(n) : -1;
  if (n <= cap) copy_out(*in_, tail + kHeaderBytes, out, n);
  if (consume || n > cap) in_->tail.store(tail + record_bytes(n), std::memory_order_release);
  return result;
}

bool Channel::ring_ready() const {
  return ringed() &&
         in_->head.load(std::memory_order_acquire) != in_->tail.load(std::memory_order_relaxed);
}

void Channel::arm() {
  if (!ringed()) return;
  in_->waiting.store(1, std::memory_order_seq_cst);
  // The caller's next look at head must not move before this store (the
  // writer's side: publish head, then read waiting).
  std::atomic_thread_fence(std::memory_order_seq_cst);
}

void Channel::disarm() {
  if (ringed()) in_->waiting.store(0, std::memory_order_relaxed);
}

bool Channel::drain_doorbells() {
  uint8_t buf[64];
  for (;;) {
    const ssize_t r = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (r > 0) continue;
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    peer_closed_ = true;  // 0: closed; ECONNRESET or anything else: gone
    return false;
  }
}

long Channel::peek(uint8_t* out, size_t cap) {
  if (!ringed()) return peek_packet(fd_, out, cap);
  const long r = take(out, cap, false);
  if (r != kEmpty) return r;
  return peer_closed_ ? 0 : -1;
}

long Channel::recv(uint8_t* out, size_t cap, int timeout_ms, SpinPolicy* spin) {
  if (!ringed()) {
    if (timeout_ms == 0) {
      for (;;) {
        const ssize_t r = ::recv(fd_, out, cap, MSG_DONTWAIT);
        if (r >= 0) return static_cast<long>(r);
        if (errno == EINTR) continue;
        if (errno == ECONNRESET) return 0;
        return -1;
      }
    }
    return recv_packet(fd_, out, cap, timeout_ms, spin);
  }
  return recv_ringed(out, cap, timeout_ms, spin);
}

long Channel::recv_ringed(uint8_t* out, size_t cap, int timeout_ms, SpinPolicy* spin) {
  long r = take(out, cap, true);
  if (r != kEmpty) return r;
  if (peer_closed_) return 0;
  if (timeout_ms == 0) return -1;
  // Spin on memory: no system call until the budget is spent, and no
  // sched_yield either (beside CPU-bound work a yield gives the core away
  // for a time slice; docs/lockstep.md, "Wall time").
  if (spin != nullptr) {
    if (const uint64_t budget = spin->budget_ns(); budget > 0) {
      const uint64_t start_ns = wall_now_ns();
      const uint64_t until = start_ns + budget;
      for (unsigned i = 1;; ++i) {
        r = take(out, cap, true);
        if (r != kEmpty) {
          spin->record(true, wall_now_ns() - start_ns);
          return r;
        }
        if ((i & 63) == 0 && wall_now_ns() >= until) break;
        cpu_relax();
      }
      spin->record(false, budget);
    }
  }
  const uint64_t deadline = timeout_ms < 0 ? 0 : wall_now_ns() + uint64_t(timeout_ms) * 1'000'000ull;
  for (;;) {
    arm();
    r = take(out, cap, true);
    if (r != kEmpty) {
      disarm();
      return r;
    }
    int wait_ms = -1;
    if (timeout_ms >= 0) {
      const uint64_t now = wall_now_ns();
      if (now >= deadline) {
        disarm();
        return -2;
      }
      wait_ms = static_cast<int>((deadline - now + 999'999) / 1'000'000);
    }
    pollfd p{fd_, POLLIN, 0};
    const int pr = poll(&p, 1, wait_ms);
    disarm();
    if (pr < 0 && errno != EINTR) return -1;
    if (pr > 0) drain_doorbells();
    r = take(out, cap, true);
    if (r != kEmpty) return r;
    if (peer_closed_) return 0;
  }
}

}  // namespace hal::host
