#include "rig/device/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <utility>

#include "rig/device/baud.hpp"

namespace rig::device {

namespace {

speed_t speed_constant(uint32_t baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    default: return B0;
  }
}

std::string baud_error(uint32_t baud) {
  std::string list;
  for (const uint32_t b : supported_bauds()) list += (list.empty() ? "" : ", ") + std::to_string(b);
  return "baud " + std::to_string(baud) + " is not a standard rate (supported: " + list + ")";
}

// Raw 8N1, no flow control, reads that never block.
bool configure_tty(int fd, uint32_t baud, const std::string& path, std::string& error) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) {
    error = path + ": tcgetattr: " + std::strerror(errno);
    return false;
  }
  cfmakeraw(&t);
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  const speed_t s = speed_constant(baud);
  if (cfsetispeed(&t, s) != 0 || cfsetospeed(&t, s) != 0 || tcsetattr(fd, TCSANOW, &t) != 0) {
    error = path + ": setting " + std::to_string(baud) + " baud 8N1 raw: " + std::strerror(errno);
    return false;
  }
  return true;
}

bool is_hang_up_errno(int e) { return e == EIO || e == ENXIO || e == ENODEV; }

}  // namespace

const char* to_string(ReadStatus s) {
  switch (s) {
    case ReadStatus::data: return "data";
    case ReadStatus::timeout: return "timeout";
    case ReadStatus::hung_up: return "hung_up";
    case ReadStatus::error: return "error";
  }
  return "?";
}

std::optional<SerialPort> SerialPort::open(const std::string& path, uint32_t baud, std::string& error) {
  return open_impl(path, baud, false, error);
}

std::optional<SerialPort> SerialPort::open_stream(const std::string& path, uint32_t baud,
                                                  std::string& error) {
  return open_impl(path, baud, true, error);
}

std::optional<SerialPort> SerialPort::open_impl(const std::string& path, uint32_t baud, bool allow_fifo,
                                                std::string& error) {
  if (!is_supported_baud(baud)) {
    error = path + ": " + baud_error(baud);
    return std::nullopt;
  }
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) {
    error = path + ": " + std::strerror(errno) + " (is the device plugged in?)";
    return std::nullopt;
  }
  const bool fifo = S_ISFIFO(st.st_mode);
  if (fifo && !allow_fifo) {
    error = path + " is a FIFO, not a terminal: a serial device must be a tty or a PTY slave";
    return std::nullopt;
  }
  if (!fifo && !S_ISCHR(st.st_mode)) {
    error = path + " is not a terminal (not a character device): a serial device must be a tty or a PTY slave";
    return std::nullopt;
  }
  // O_NONBLOCK so that open() does not wait for carrier on a real tty;
  // CLOCAL is set right after, and reads never block anyway (VMIN = 0).
  const int flags = (fifo ? O_RDONLY : O_RDWR) | O_NOCTTY | O_CLOEXEC | O_NONBLOCK;
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) {
    error = path + ": " + std::strerror(errno);
    return std::nullopt;
  }
  if (!fifo) {
    if (!::isatty(fd)) {
      ::close(fd);
      error = path + " is not a terminal (a character device without line settings): "
              "a serial device must be a tty or a PTY slave";
      return std::nullopt;
    }
    // What arrived before this open is stale: flushed, with echo already
    // off so that nothing arriving now goes back to the device, and before
    // going raw, so that every byte after the flush is kept (a peer that
    // waits for raw mode before sending loses nothing; bytes between the
    // flush and raw mode wait in the line discipline and are read raw).
    termios quiet{};
    if (tcgetattr(fd, &quiet) == 0) {
      quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO | ECHOE | ECHOK | ECHONL);
      tcsetattr(fd, TCSANOW, &quiet);
    }
    tcflush(fd, TCIOFLUSH);
    if (!configure_tty(fd, baud, path, error)) {
      ::close(fd);
      return std::nullopt;
    }
  }
  return SerialPort(fd, path, baud, fifo ? PortKind::fifo : PortKind::tty, allow_fifo);
}

SerialPort::SerialPort(SerialPort&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      path_(std::move(other.path_)),
      baud_(other.baud_),
      kind_(other.kind_),
      allow_fifo_(other.allow_fifo_),
      hang_ups_(other.hang_ups_) {}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    path_ = std::move(other.path_);
    baud_ = other.baud_;
    kind_ = other.kind_;
    allow_fifo_ = other.allow_fifo_;
    hang_ups_ = other.hang_ups_;
  }
  return *this;
}

SerialPort::~SerialPort() { close(); }

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void SerialPort::hang_up() {
  ++hang_ups_;
  close();
}

ReadResult SerialPort::read_available(std::vector<uint8_t>& out) {
  uint8_t buf[512];
  size_t total = 0;
  for (;;) {
    ReadResult r = read(buf, sizeof buf, 0);
    out.insert(out.end(), buf, buf + r.bytes);
    total += r.bytes;
    if (r.status == ReadStatus::data) continue;
    r.bytes = total;
    return r;
  }
}

ReadResult SerialPort::read(uint8_t* out, size_t cap, int timeout_ms) {
  ReadResult r;
  if (fd_ < 0) {
    r.status = ReadStatus::hung_up;
    r.error = path_ + ": not open (hung up earlier; reopen() it)";
    return r;
  }
  pollfd p{fd_, POLLIN, 0};
  const int n = ::poll(&p, 1, timeout_ms);
  if (n < 0) {
    if (errno == EINTR) return r;  // a signal (SIGINT in monitor): the caller looks at its flag
    r.status = ReadStatus::error;
    r.error = path_ + ": poll: " + std::strerror(errno);
    return r;
  }
  if (n == 0) return r;
  // Bytes that arrived before the hang-up are still delivered first.
  if (p.revents & POLLIN) {
    const ssize_t got = ::read(fd_, out, cap);
    if (got > 0) {
      r.status = ReadStatus::data;
      r.bytes = static_cast<size_t>(got);
      return r;
    }
    if (got < 0 && (errno == EAGAIN || errno == EINTR)) return r;
    if (got < 0 && !is_hang_up_errno(errno)) {
      r.status = ReadStatus::error;
      r.error = path_ + ": read: " + std::strerror(errno);
      close();
      return r;
    }
    // got == 0 with POLLIN: a FIFO whose writers are gone; EIO and friends:
    // the tty's far end went away.
    if (got == 0 && kind_ == PortKind::tty && !(p.revents & POLLHUP)) return r;
  } else if (!(p.revents & (POLLHUP | POLLERR | POLLNVAL))) {
    return r;
  }
  r.status = ReadStatus::hung_up;
  r.error = path_ + ": hung up (device unplugged or its far end closed)";
  hang_up();
  return r;
}

bool SerialPort::write_all(const uint8_t* data, size_t n, int timeout_ms, std::string& error) {
  if (fd_ < 0) {
    error = path_ + ": not open (hung up earlier; reopen() it)";
    return false;
  }
  if (kind_ == PortKind::fifo) {
    error = path_ + ": a FIFO opened for reading cannot be written";
    return false;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd_, data + done, n - done);
    if (w > 0) {
      done += static_cast<size_t>(w);
      continue;
    }
    if (w < 0 && is_hang_up_errno(errno)) {
      error = path_ + ": hung up while writing (device unplugged or its far end closed)";
      hang_up();
      return false;
    }
    if (w < 0 && errno != EAGAIN && errno != EINTR) {
      error = path_ + ": write: " + std::strerror(errno);
      close();
      return false;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      error = path_ + ": the line took " + std::to_string(done) + " of " + std::to_string(n) +
              " bytes within " + std::to_string(timeout_ms) + " ms";
      return false;
    }
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) > 0 && (p.revents & (POLLHUP | POLLERR))) {
      error = path_ + ": hung up while writing (device unplugged or its far end closed)";
      hang_up();
      return false;
    }
  }
  return true;
}

bool SerialPort::set_baud(uint32_t baud, std::string& error) {
  if (!is_supported_baud(baud)) {
    error = path_ + ": " + baud_error(baud);
    return false;
  }
  if (fd_ < 0) {
    error = path_ + ": not open";
    return false;
  }
  if (kind_ == PortKind::tty && !configure_tty(fd_, baud, path_, error)) return false;
  baud_ = baud;
  return true;
}

void SerialPort::discard_input() {
  if (fd_ >= 0 && kind_ == PortKind::tty) tcflush(fd_, TCIFLUSH);
}

bool SerialPort::reopen(std::string& error) {
  close();
  auto again = open_impl(path_, baud_, allow_fifo_, error);
  if (!again) return false;
  fd_ = std::exchange(again->fd_, -1);
  kind_ = again->kind_;
  return true;
}

bool SerialPort::wait_reconnect(int timeout_ms, int retry_ms, std::string& error) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    if (reopen(error)) return true;
    if (std::chrono::steady_clock::now() + std::chrono::milliseconds(retry_ms) > deadline) {
      error += " (gave up reconnecting after " + std::to_string(timeout_ms) + " ms)";
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(retry_ms));
  }
}

}  // namespace rig::device
