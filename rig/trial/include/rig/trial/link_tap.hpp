#pragma once
// A live, read-only copy of the bytes an emulated link delivers
// (`lgmd-rig run --tap detector_fc=PATH`): a PTY whose slave is linked at
// PATH, for `lgmd-rig monitor PATH --as detector`, `cat`, or a ground tool
// to read while the trial runs. The trial never waits for the reader: at
// most kCapacityBytes wait unread in the PTY, and bytes that would go past
// that (a reader that stopped, or none at all) are dropped and counted.
// What the reader writes to the PTY is never read: the tap changes nothing
// in the trial. A reader that opens it late first reads up to
// kCapacityBytes of older bytes.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "rig/process/pty_pair.hpp"

namespace rig::trial {

class LinkTap {
 public:
  // The PTY's line-discipline buffer is 4 KiB; the rig stays within it.
  static constexpr size_t kCapacityBytes = 4095;

  // A PTY linked (symlink) at `path`; an earlier tap's symlink there is
  // replaced, anything else at `path` is refused. nullptr with `error`
  // naming the link and path when it cannot be made.
  static std::unique_ptr<LinkTap> open(const std::string& link, const std::string& path, std::string& error);
  ~LinkTap();  // removes the symlink; a reader then reads end of file or EIO
  LinkTap(const LinkTap&) = delete;
  LinkTap& operator=(const LinkTap&) = delete;

  // Never blocks: what does not fit is dropped and counted.
  void write(const uint8_t* data, size_t n);

  const std::string& link() const { return link_; }
  const std::string& path() const { return path_; }
  const std::string& device() const { return pty_->slave_path(); }
  uint64_t bytes() const { return bytes_; }
  uint64_t dropped() const { return dropped_; }

 private:
  LinkTap(std::string link, std::string path, std::unique_ptr<rig::process::PtyPair> pty);
  std::string link_, path_;
  std::unique_ptr<rig::process::PtyPair> pty_;  // the rig keeps the slave open: the master never sees EIO
  uint64_t bytes_ = 0, dropped_ = 0;
};

}  // namespace rig::trial
