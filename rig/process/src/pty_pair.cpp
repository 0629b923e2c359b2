#include "rig/process/pty_pair.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace rig::process {
namespace {

uint64_t now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000u + static_cast<uint64_t>(ts.tv_nsec) / 1000000u;
}

int left_ms(uint64_t deadline) {
  const uint64_t t = now_ms();
  return t >= deadline ? 0 : static_cast<int>(deadline - t);
}

}  // namespace

std::unique_ptr<PtyPair> PtyPair::open(std::string& error) {
  termios raw{};
  cfmakeraw(&raw);
  raw.c_cflag |= CLOCAL | CREAD;
  cfsetspeed(&raw, B115200);
  int master = -1, slave = -1;
  char name[128] = {};
  if (openpty(&master, &slave, name, &raw, nullptr) != 0) {
    error = std::string("openpty: ") + std::strerror(errno);
    return nullptr;
  }
  fcntl(master, F_SETFD, FD_CLOEXEC);
  fcntl(slave, F_SETFD, FD_CLOEXEC);
  fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
  return std::unique_ptr<PtyPair>(new PtyPair(master, slave, name));
}

PtyPair::PtyPair(int master, int slave, std::string path)
    : master_(master), slave_(slave), slave_path_(std::move(path)) {}

PtyPair::~PtyPair() {
  release_slave();
  hang_up();
}

void PtyPair::release_slave() {
  if (slave_ >= 0) close(slave_);
  slave_ = -1;
}

void PtyPair::hang_up() {
  if (master_ >= 0) close(master_);
  master_ = -1;
}

size_t PtyPair::readable() const {
  int n = 0;
  if (master_ < 0 || ioctl(master_, FIONREAD, &n) != 0 || n < 0) return 0;
  return static_cast<size_t>(n);
}

bool PtyPair::write(const uint8_t* data, size_t n, uint32_t timeout_ms) {
  const uint64_t deadline = now_ms() + timeout_ms;
  size_t done = 0;
  while (done < n) {
    if (master_ < 0) return false;
    const ssize_t w = ::write(master_, data + done, n - done);
    if (w > 0) {
      done += static_cast<size_t>(w);
      continue;
    }
    if (w < 0 && errno != EAGAIN && errno != EINTR) return false;
    const int wait = left_ms(deadline);
    if (wait == 0) return false;
    pollfd p{master_, POLLOUT, 0};
    poll(&p, 1, wait);
  }
  return true;
}

bool PtyPair::read_exact(uint8_t* out, size_t n, uint32_t timeout_ms, size_t& got) {
  got = 0;
  const uint64_t deadline = now_ms() + timeout_ms;
  while (got < n) {
    if (master_ < 0) return false;
    const ssize_t r = ::read(master_, out + got, n - got);
    if (r > 0) {
      got += static_cast<size_t>(r);
      continue;
    }
    if (r == 0 || (errno != EAGAIN && errno != EINTR)) return false;  // EIO: slave closed
    const int wait = left_ms(deadline);
    if (wait == 0) return false;
    pollfd p{master_, POLLIN, 0};
    poll(&p, 1, wait);
  }
  return true;
}

}  // namespace rig::process
