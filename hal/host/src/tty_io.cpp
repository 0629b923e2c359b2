#include "tty_io.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "wall_clock.hpp"

namespace hal::host {
namespace {

speed_t termios_speed(uint32_t baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    default: return B0;  // a PTY ignores the speed; a real tty keeps its own
  }
}

int remaining_ms(uint64_t deadline_ns) {
  const uint64_t now = wall_now_ns();
  if (now >= deadline_ns) return 0;
  return static_cast<int>((deadline_ns - now + 999999) / 1000000);
}

}  // namespace

int open_tty_raw(const std::string& path, uint32_t baud, std::string& error) {
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = path + ": " + std::strerror(errno);
    return -1;
  }
  termios t{};
  if (tcgetattr(fd, &t) != 0) {
    error = path + ": not a terminal (" + std::strerror(errno) + ")";
    close(fd);
    return -1;
  }
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cc[VMIN] = 1;
  t.c_cc[VTIME] = 0;
  if (const speed_t s = termios_speed(baud); s != B0) cfsetspeed(&t, s);
  if (tcsetattr(fd, TCSANOW, &t) != 0) {
    error = path + ": cannot set raw mode (" + std::strerror(errno) + ")";
    close(fd);
    return -1;
  }
  return fd;
}

IoResult read_exact(int fd, uint8_t* out, size_t n, uint32_t timeout_ms, size_t& got) {
  got = 0;
  const uint64_t deadline = wall_now_ns() + uint64_t{timeout_ms} * 1000000ull;
  while (got < n) {
    const ssize_t r = read(fd, out + got, n - got);
    if (r > 0) {
      got += static_cast<size_t>(r);
      continue;
    }
    if (r == 0 || (r < 0 && errno == EIO)) return IoResult::hung_up;
    if (errno != EAGAIN && errno != EINTR) return IoResult::error;
    const int wait_ms = remaining_ms(deadline);
    if (wait_ms == 0) return IoResult::timeout;
    pollfd p{fd, POLLIN, 0};
    poll(&p, 1, wait_ms);
  }
  return IoResult::ok;
}

size_t read_available(int fd, uint8_t* out, size_t cap, bool& hung_up) {
  const ssize_t r = read(fd, out, cap);
  if (r > 0) return static_cast<size_t>(r);
  if (r == 0 || errno == EIO) hung_up = true;
  return 0;
}

IoResult write_all(int fd, const uint8_t* data, size_t n, uint32_t timeout_ms) {
  const uint64_t deadline = wall_now_ns() + uint64_t{timeout_ms} * 1000000ull;
  size_t done = 0;
  while (done < n) {
    const ssize_t w = write(fd, data + done, n - done);
    if (w > 0) {
      done += static_cast<size_t>(w);
      continue;
    }
    if (w < 0 && errno == EIO) return IoResult::hung_up;
    if (w < 0 && errno != EAGAIN && errno != EINTR) return IoResult::error;
    const int wait_ms = remaining_ms(deadline);
    if (wait_ms == 0) return IoResult::timeout;
    pollfd p{fd, POLLOUT, 0};
    poll(&p, 1, wait_ms);
  }
  return IoResult::ok;
}

bool tty_hung_up(int fd) {
  pollfd p{fd, 0, 0};
  if (poll(&p, 1, 0) < 0) return false;
  return (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
}

void close_fd(int fd) {
  if (fd >= 0) close(fd);
}

}  // namespace hal::host
