#include "seqpacket_io.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <cerrno>

#include "wall_clock.hpp"

namespace hal::host {

bool send_packet(int fd, const uint8_t* data, size_t n) {
  for (;;) {
    const ssize_t w = send(fd, data, n, MSG_NOSIGNAL);
    if (w == static_cast<ssize_t>(n)) return true;
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno == EAGAIN) {
      pollfd p{fd, POLLOUT, 0};
      poll(&p, 1, 1000);
      continue;
    }
    return false;
  }
}

long recv_packet(int fd, uint8_t* out, size_t cap, int timeout_ms, SpinPolicy* spin) {
  bool try_blocking = timeout_ms < 0;
  if (spin != nullptr && timeout_ms != 0) {
    if (const uint64_t budget = spin->budget_ns(); budget > 0) {
      const uint64_t start_ns = wall_now_ns();
      const long r = spin_recv_packet(fd, out, cap, budget);
      spin->record(r != -2, wall_now_ns() - start_ns);
      if (r != -2) return r;
    }
  }
  for (;;) {
    if (try_blocking) {
      // No bound: one blocking recv (a poll first would be a second system
      // call per lockstep grant). EAGAIN: the descriptor is O_NONBLOCK, so poll.
      const ssize_t r = recv(fd, out, cap, 0);
      if (r >= 0) return static_cast<long>(r);
      if (errno == EINTR) continue;
      if (errno == ECONNRESET) return 0;
      if (errno != EAGAIN && errno != EWOULDBLOCK) return -1;
      try_blocking = false;
    }
    pollfd p{fd, POLLIN, 0};
    const int pr = poll(&p, 1, timeout_ms);
    if (pr == 0) return -2;
    if (pr < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    const ssize_t r = recv(fd, out, cap, MSG_DONTWAIT);
    if (r >= 0) return static_cast<long>(r);
    if (errno == EAGAIN || errno == EINTR) continue;
    if (errno == ECONNRESET) return 0;
    return -1;
  }
}

long spin_recv_packet(int fd, uint8_t* out, size_t cap, uint64_t spin_ns) {
  const uint64_t until = wall_now_ns() + spin_ns;
  do {
    const ssize_t r = recv(fd, out, cap, MSG_DONTWAIT);
    if (r >= 0) return static_cast<long>(r);
    if (errno == ECONNRESET) return 0;
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return -1;
    // No sched_yield here: beside CPU-bound work a yield hands the core
    // away for a whole time slice (docs/lockstep.md, "Wall time").
  } while (wall_now_ns() < until);
  return -2;
}

long peek_packet(int fd, uint8_t* out, size_t cap) {
  for (;;) {
    const ssize_t r = recv(fd, out, cap, MSG_PEEK | MSG_DONTWAIT);
    if (r >= 0) return static_cast<long>(r);
    if (errno == EINTR) continue;
    if (errno == ECONNRESET) return 0;
    return -1;
  }
}

int wait_readable(int a, int b, int timeout_ms) {
  pollfd p[2] = {{a, POLLIN, 0}, {b, POLLIN, 0}};
  for (;;) {
    const int r = poll(p, 2, timeout_ms);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return 0;
    return (p[0].revents != 0 ? 1 : 0) | (p[1].revents != 0 ? 2 : 0);
  }
}

bool is_seqpacket_socket(int fd) {
  int type = 0;
  socklen_t len = sizeof type;
  return getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &len) == 0 && type == SOCK_SEQPACKET;
}

}  // namespace hal::host
