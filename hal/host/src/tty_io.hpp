#pragma once
// System calls on a PTY slave or tty: open in raw mode, exact reads with a
// wall bound, hang-up detection.
#include <cstddef>
#include <cstdint>
#include <string>

namespace hal::host {

// Opens path read/write, non-blocking, raw (no echo, no line editing, 8N1,
// every byte value passes), at baud where termios has that speed. Returns
// the fd, or -1 with error naming the path and the reason.
int open_tty_raw(const std::string& path, uint32_t baud, std::string& error);

enum class IoResult : uint8_t { ok, timeout, hung_up, error };

// Reads exactly n bytes, waiting at most timeout_ms of wall time in total.
// `got` tells how many arrived.
IoResult read_exact(int fd, uint8_t* out, size_t n, uint32_t timeout_ms, size_t& got);
// Whatever is there now, without waiting (0 when none). Sets hung_up on EIO/HUP.
size_t read_available(int fd, uint8_t* out, size_t cap, bool& hung_up);
// Writes all n bytes, waiting (bounded) while the tty's buffer is full.
IoResult write_all(int fd, const uint8_t* data, size_t n, uint32_t timeout_ms);
bool tty_hung_up(int fd);
void close_fd(int fd);

}  // namespace hal::host
