#pragma once
// A serial device opened raw: a tty (/dev/ttyUSB0, /dev/ttyACM0, a
// /dev/serial/by-id/... link) or a PTY slave standing in for one.
//
// Line settings: cfmakeraw, 8N1, no hardware or software flow control,
// CLOCAL | CREAD (modem lines ignored, receiver on), VMIN = 0 and VTIME = 0
// so read() never blocks (timeouts are poll()'s). Opened O_NOCTTY (the rig
// never becomes the port's controlling process) and O_CLOEXEC (firmware
// processes the rig starts do not inherit it).
//
// Hang-up: a USB-serial adapter unplugged, or the far end of a PTY closed,
// shows as POLLHUP, EIO, ENXIO or ENODEV. read() and write() then report
// `hung_up`, close the descriptor and keep the path and baud.
//
// Reconnect policy: the port never reopens by itself. After a hang-up the
// caller decides: reopen() tries the same path at the same baud once (it
// fails, naming the path, while the device is absent), wait_reconnect()
// retries it every `retry_ms` up to a bound. A device that comes back under
// the same path (a udev /dev/serial/by-id/ link follows the adapter; a bare
// /dev/ttyUSBn may be renumbered) is the same device to this class; bytes
// sent while it was away are lost and not replayed.
//
// FIFOs: open_stream() also accepts a named pipe (a recorded stream fed with
// cat, or a tap). A FIFO has no line settings, and its writer closing is a
// hang-up like a tty's.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rig::device {

enum class ReadStatus : uint8_t {
  data,     // `bytes` bytes were read
  timeout,  // nothing arrived within the timeout
  hung_up,  // the device went away (unplugged, far end closed); now closed
  error,    // another I/O error (`error` says which); now closed
};
const char* to_string(ReadStatus s);

struct ReadResult {
  ReadStatus status = ReadStatus::timeout;
  size_t bytes = 0;
  std::string error;  // hung_up / error: what happened, naming the path
};

enum class PortKind : uint8_t { tty, fifo };

class SerialPort {
 public:
  // Opens a tty at `baud` raw 8N1. A path that is not a terminal (a regular
  // file, a FIFO, a directory) or a baud outside supported_bauds() is
  // refused: nullopt, and `error` says what was wrong, naming the path or
  // the value.
  static std::optional<SerialPort> open(const std::string& path, uint32_t baud, std::string& error);
  // As open(), and also a FIFO (no line settings; `baud` is still checked).
  static std::optional<SerialPort> open_stream(const std::string& path, uint32_t baud,
                                               std::string& error);

  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort();

  // Waits up to timeout_ms (0: no wait) for bytes; reads at most cap.
  ReadResult read(uint8_t* out, size_t cap, int timeout_ms);
  // Appends every byte that has arrived to `out`, without waiting. The
  // result says how it stopped: timeout (nothing more for now), hung_up or
  // error (then closed, as read()); `bytes` counts what was appended.
  ReadResult read_available(std::vector<uint8_t>& out);
  // Writes every byte, waiting up to timeout_ms in total for the line to
  // take them. False with `error` set on timeout, hang-up or error (a
  // hang-up also closes the port: is_open() turns false).
  bool write_all(const uint8_t* data, size_t n, int timeout_ms, std::string& error);

  // A new line speed on an open tty (probe walks the rates); refused like open().
  bool set_baud(uint32_t baud, std::string& error);
  // Bytes received but not yet read are dropped (after a baud change).
  void discard_input();

  // Reconnect (see the policy above). Both reopen with the original path,
  // baud and kind, and fail while the device is absent.
  bool reopen(std::string& error);
  bool wait_reconnect(int timeout_ms, int retry_ms, std::string& error);
  void close();

  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  uint32_t baud() const { return baud_; }
  PortKind kind() const { return kind_; }
  uint32_t hang_ups() const { return hang_ups_; }

 private:
  SerialPort(int fd, std::string path, uint32_t baud, PortKind kind, bool allow_fifo)
      : fd_(fd), path_(std::move(path)), baud_(baud), kind_(kind), allow_fifo_(allow_fifo) {}
  static std::optional<SerialPort> open_impl(const std::string& path, uint32_t baud, bool allow_fifo,
                                             std::string& error);
  void hang_up();

  int fd_ = -1;
  std::string path_;
  uint32_t baud_ = 0;
  PortKind kind_ = PortKind::tty;
  bool allow_fifo_ = false;
  uint32_t hang_ups_ = 0;
};

}  // namespace rig::device
