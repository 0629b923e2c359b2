#pragma once
// A PTY pair whose master the rig keeps: the firmware opens the slave by
// path. Both sides raw (no echo, no line editing, every byte value passes).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace rig::process {

class PtyPair {
 public:
  // nullptr with error when the system has no PTYs left.
  static std::unique_ptr<PtyPair> open(std::string& error);
  ~PtyPair();
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;

  const std::string& slave_path() const { return slave_path_; }
  int master_fd() const { return master_; }
  int slave_fd() const { return slave_; }  // -1 after release_slave()
  // The rig holds the slave open until the firmware has opened it (Hello):
  // a master whose slave was never opened reads EIO.
  void release_slave();
  // Writes all bytes to the master (bounded wall wait); false on hang-up.
  bool write(const uint8_t* data, size_t n, uint32_t timeout_ms);
  // Reads exactly n bytes from the master; false (got < n) on timeout or hang-up.
  bool read_exact(uint8_t* out, size_t n, uint32_t timeout_ms, size_t& got);
  // Bytes waiting to be read on the master now (FIONREAD).
  size_t readable() const;
  // Closes the master: the firmware's Uart::state() reports closed.
  void hang_up();
  bool hung_up() const { return master_ < 0; }

 private:
  PtyPair(int master, int slave, std::string path);
  int master_;
  int slave_;
  std::string slave_path_;
};

}  // namespace rig::process
