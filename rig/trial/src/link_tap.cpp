#include "rig/trial/link_tap.hpp"

#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace rig::trial {

std::unique_ptr<LinkTap> LinkTap::open(const std::string& link, const std::string& path, std::string& error) {
  const std::string what = "--tap " + link + "=" + path;
  if (path.empty()) {
    error = what + ": no path";
    return nullptr;
  }
  struct stat st{};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISLNK(st.st_mode)) {
      error = what + ": something other than a symlink is there (the tap is made as a symlink to a PTY)";
      return nullptr;
    }
    if (::unlink(path.c_str()) != 0) {
      error = what + ": cannot replace the earlier symlink: " + std::strerror(errno);
      return nullptr;
    }
  }
  auto pty = rig::process::PtyPair::open(error);
  if (!pty) {
    error = what + ": " + error;
    return nullptr;
  }
  if (::symlink(pty->slave_path().c_str(), path.c_str()) != 0) {
    error = what + ": cannot link " + pty->slave_path() + " there: " + std::strerror(errno);
    return nullptr;
  }
  return std::unique_ptr<LinkTap>(new LinkTap(link, path, std::move(pty)));
}

LinkTap::LinkTap(std::string link, std::string path, std::unique_ptr<rig::process::PtyPair> pty)
    : link_(std::move(link)), path_(std::move(path)), pty_(std::move(pty)) {}

LinkTap::~LinkTap() {
  // Only our own symlink: one that now points elsewhere is someone else's.
  char target[256] = {};
  const ssize_t n = ::readlink(path_.c_str(), target, sizeof target - 1);
  if (n > 0 && std::string(target, static_cast<size_t>(n)) == pty_->slave_path()) ::unlink(path_.c_str());
}

void LinkTap::write(const uint8_t* data, size_t n) {
  // Unread bytes wait in the slave's input; the rig's own slave fd sees them.
  int unread = 0;
  if (::ioctl(pty_->slave_fd(), FIONREAD, &unread) != 0 || unread < 0) unread = static_cast<int>(kCapacityBytes);
  const size_t room = kCapacityBytes > static_cast<size_t>(unread) ? kCapacityBytes - static_cast<size_t>(unread) : 0;
  size_t done = 0;
  while (done < n && done < room) {
    const ssize_t w = ::write(pty_->master_fd(), data + done, std::min(n, room) - done);
    if (w <= 0) break;  // EAGAIN: the PTY is full after all
    done += static_cast<size_t>(w);
  }
  bytes_ += done;
  dropped_ += n - done;
}

}  // namespace rig::trial
